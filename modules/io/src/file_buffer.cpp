#include "file_buffer.h"

#include <crass/io/atomic_file.h>

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace crass::detail {

namespace {

// Closes the descriptor on every path out of the constructor.
struct Descriptor {
  int fd;
  ~Descriptor()
  {
    if (fd >= 0)
      ::close(fd);
  }
};

} // namespace

FileBuffer::FileBuffer(const std::string& path)
{
  if (path == kStdinPath) {
    readStream(STDIN_FILENO, path);
    return;
  }
  // O_NONBLOCK: opening a FIFO must not wait for a writer; regular files ignore it.
  Descriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (file.fd < 0)
    throw IoError(path, std::string("cannot open: ") + std::strerror(errno));
  struct stat info {};
  if (::fstat(file.fd, &info) != 0)
    throw IoError(path, std::string("cannot stat: ") + std::strerror(errno));
  if (S_ISDIR(info.st_mode))
    throw IoError(path, "is a directory, not a point cloud file");
  if (!S_ISREG(info.st_mode))
    throw IoError(path, "not a regular file");
  size_ = static_cast<std::size_t>(info.st_size);
  // Uninitialised on purpose: every byte is overwritten by read().
  data_.reset(new char[size_ == 0 ? 1 : size_]);
  std::size_t done = 0;
  while (done < size_) {
    const ssize_t got = ::read(file.fd, data_.get() + done, size_ - done);
    if (got < 0) {
      if (errno == EINTR)
        continue;
      throw IoError(path, std::string("read failed: ") + std::strerror(errno));
    }
    if (got == 0) // the file shrank while we read it
      break;
    done += static_cast<std::size_t>(got);
  }
  size_ = done;
}

void
FileBuffer::readStream(int fd, const std::string& path)
{
  // A pipe has no size: grow the buffer by doubling as the data comes.
  std::size_t capacity = 1 << 16;
  data_.reset(new char[capacity]);
  size_ = 0;
  for (;;) {
    if (size_ == capacity) {
      std::unique_ptr<char[]> bigger(new char[2 * capacity]);
      std::memcpy(bigger.get(), data_.get(), size_);
      data_ = std::move(bigger);
      capacity *= 2;
    }
    const ssize_t got = ::read(fd, data_.get() + size_, capacity - size_);
    if (got < 0) {
      if (errno == EINTR)
        continue;
      throw IoError(path, std::string("read failed: ") + std::strerror(errno));
    }
    if (got == 0)
      break;
    size_ += static_cast<std::size_t>(got);
  }
}

} // namespace crass::detail
