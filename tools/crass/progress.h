#pragma once

// Progress on stderr: a percentage bar on a terminal for stages that take more than a
// second, one line per finished stage otherwise; nothing with --quiet.

#include <chrono>
#include <mutex>
#include <string>

namespace crass::cli {

class Progress {
public:
  /// `quiet`: print nothing. The bar needs stderr to be a terminal.
  explicit Progress(bool quiet);

  /// A stage reports how far it is (0-1).
  void
  update(const std::string& stage, double fraction);

  /// One line for a finished stage (and the end of its bar).
  void
  finished(const std::string& scan, const std::string& stage, double seconds);

private:
  bool quiet_;
  bool terminal_;
  std::mutex mutex_;
  std::string stage_;
  std::chrono::steady_clock::time_point started_;
  bool bar_shown_ = false;
};

} // namespace crass::cli
