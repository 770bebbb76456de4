#pragma once

#include <crass/io/atomic_file.h> // IoError

#include <cstddef>
#include <string>

namespace crass::detail {

/// Throws the reader's one-line error naming the file: "PATH: WHAT".
[[noreturn]] inline void
fail(const std::string& path, const std::string& what)
{
  throw IoError(path, what);
}

/// Throws the reader's one-line error naming the file and the line: "PATH: line N: WHAT".
[[noreturn]] inline void
failAt(const std::string& path, std::size_t line, const std::string& what)
{
  throw IoError(path, "line " + std::to_string(line) + ": " + what);
}

} // namespace crass::detail
