#pragma once

// Small helpers shared by the subcommands of `crass`: argument parsing, exit codes.

#include <stdexcept>
#include <string>
#include <vector>

namespace crass::cli {

/// Exit codes of every subcommand.
enum Exit { kOk = 0, kFailed = 1, kUsage = 2 };

/// Command-line arguments after the subcommand, parsed against a list of options
/// that take a value and a list of flags. Throws UsageError on anything else.
class Arguments {
public:
  Arguments(const std::vector<std::string>& args,
            const std::vector<std::string>& valued,
            const std::vector<std::string>& flags);

  bool
  has(const std::string& option) const;
  /// The last value given for `option`, or `fallback`.
  std::string
  value(const std::string& option, const std::string& fallback = "") const;
  /// Every value given for a repeatable option (--set).
  std::vector<std::string>
  values(const std::string& option) const;
  /// A non-negative integer option; throws UsageError when it is not one.
  unsigned
  count(const std::string& option, unsigned fallback) const;

  const std::vector<std::string>&
  positional() const
  {
    return positional_;
  }

private:
  std::vector<std::pair<std::string, std::string>> options_;
  std::vector<std::string> positional_;
};

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

} // namespace crass::cli
