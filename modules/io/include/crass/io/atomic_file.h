#pragma once

#include <functional>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>

namespace crass {

/// An I/O failure. Its message names the file ("FILE: what went wrong"), and `file()`
/// gives the file itself (empty for a failure of no one file, such as an unknown
/// format name), so that callers need not parse the message.
class IoError : public std::runtime_error {
public:
  /// A failure of no one file: the message as given.
  explicit IoError(const std::string& message) : std::runtime_error(message) {}

  /// A failure of `file`: the message is "file: what".
  IoError(const std::string& file, const std::string& what)
  : std::runtime_error(file + ": " + what), file_(std::make_shared<const std::string>(file))
  {}

  /// The file the failure is about, or an empty string.
  const std::string&
  file() const noexcept
  {
    static const std::string none;
    return file_ ? *file_ : none;
  }

private:
  std::shared_ptr<const std::string> file_; // shared: copying an exception must not throw
};

/// The path that stands for standard output in writeFileAtomically and the writers
/// (`-` on the command line): written in place, with no temporary file.
inline const std::string kStdoutPath = "/dev/stdout";

/// The path that stands for standard input in the readers (`-` on the command line):
/// read to its end, whatever it is (a pipe, a terminal, a redirected file).
inline const std::string kStdinPath = "/dev/stdin";

/// Writes `path` atomically and durably: `write` fills a temporary file in the same
/// directory (`.crass-<pid>-<random>.tmp`, short so that 255-byte names work), which
/// is fsynced, renamed onto `path` only when everything was written, and then the
/// directory is fsynced, so after a crash or power loss `path` is either the old file
/// or the complete new one. An existing `path` keeps its permission bits (a 0600 scan
/// stays 0600); a new one gets 0666 minus the umask.
///
/// On any failure the temporary file is removed, `path` is left as it was, and an
/// IoError naming the file is thrown. While it exists, the temporary file is
/// registered with a SIGINT/SIGTERM/SIGHUP handler (installed by each write on the
/// signals that still have their default action) that unlinks it and re-raises the signal;
/// only SIGKILL or a power loss can leave one behind, and the next write into that
/// directory removes temporaries whose process is gone.
///
/// `path` equal to kStdoutPath writes to standard output directly.
void
writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// Removes the temporary files of writeFileAtomically in `directory` whose writing
/// process no longer runs (left by SIGKILL). Returns how many were removed; errors are
/// ignored.
std::size_t
removeStaleTemporaries(const std::string& directory);

/// True when `name` (a file name, no directory) has the form of one of
/// writeFileAtomically's temporary files.
bool
isTemporaryName(const std::string& name);

} // namespace crass
