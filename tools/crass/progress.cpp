#include "progress.h"

#include <cstdio>

#include <unistd.h>

namespace crass::cli {

Progress::Progress(bool quiet) : quiet_(quiet), terminal_(::isatty(2) != 0)
{}

void
Progress::update(const std::string& stage, double fraction)
{
  if (quiet_ || !terminal_)
    return;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (stage != stage_) {
    stage_ = stage;
    started_ = now;
    bar_shown_ = false;
  }
  // Only stages that last more than a second get a bar.
  if (std::chrono::duration<double>(now - started_).count() < 1.0)
    return;
  const int width = 30;
  const int filled = static_cast<int>(fraction * width + 0.5);
  std::fprintf(stderr, "\r  %-12s [%.*s%*s] %3d%%", stage.c_str(), filled,
               "==============================", width - filled, "", static_cast<int>(fraction * 100.0 + 0.5));
  std::fflush(stderr);
  bar_shown_ = true;
}

void
Progress::finished(const std::string& scan, const std::string& stage, double seconds)
{
  if (quiet_)
    return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (bar_shown_)
    std::fputc('\n', stderr);
  bar_shown_ = false;
  stage_.clear();
  std::fprintf(stderr, "%s: %s %.2f s\n", scan.c_str(), stage.c_str(), seconds);
}

} // namespace crass::cli
