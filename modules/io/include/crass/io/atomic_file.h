#pragma once

#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>

namespace crass {

/// An I/O failure; the message names the file.
class IoError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Writes `path` atomically: `write` fills a temporary file next to it, which is
/// renamed onto `path` only when everything was written. On any failure the temporary
/// file is removed, `path` is left as it was, and an IoError naming the file is thrown.
void
writeFileAtomically(const std::string& path,
                    const std::function<void(std::ostream&)>& write);

} // namespace crass
