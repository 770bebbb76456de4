#pragma once

// What every libFuzzer target of crass shares: the input goes into an in-memory file
// (memfd) that the reader opens by path, as it opens any scan, and anything but the
// project's own error type is a finding (libFuzzer reports the abort with the input).

#include <crass/io/atomic_file.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include <sys/mman.h>
#include <unistd.h>

namespace crass::fuzz {

/// A path naming `size` bytes of `data` as a regular file.
inline std::string
memoryFile(const std::uint8_t* data, std::size_t size)
{
  static const int fd = ::memfd_create("crass-fuzz", MFD_CLOEXEC);
  if (fd < 0 || ::ftruncate(fd, 0) != 0)
    std::abort();
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::pwrite(fd, data + done, size - done, static_cast<off_t>(done));
    if (n <= 0)
      std::abort();
    done += static_cast<std::size_t>(n);
  }
  return "/proc/self/fd/" + std::to_string(fd);
}

/// Runs `body`; the error type `Allowed` is a clean rejection, everything else aborts.
template <typename Allowed, typename Body>
int
expectOwnErrors(Body&& body)
{
  try {
    body();
  }
  catch (const Allowed&) {
  }
  catch (const std::exception& e) {
    std::fprintf(stderr, "foreign exception: %s\n", e.what());
    std::abort();
  }
  catch (...) {
    std::fprintf(stderr, "exception of an unknown type\n");
    std::abort();
  }
  return 0;
}

} // namespace crass::fuzz
