#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace crass::detail {

/// The whole content of a file, read in one go so that parsers work on memory and
/// never call a stream per point. Throws IoError naming the file when it cannot be
/// opened or read, or is not a regular file.
class FileBuffer {
public:
  explicit FileBuffer(const std::string& path);

  std::string_view
  view() const
  {
    return {data_.get(), size_};
  }

  std::size_t
  size() const
  {
    return size_;
  }

private:
  void
  readStream(int fd, const std::string& path);

  std::unique_ptr<char[]> data_;
  std::size_t size_ = 0;
};

} // namespace crass::detail
