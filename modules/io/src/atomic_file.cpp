#include <crass/io/atomic_file.h>

#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <random>
#include <streambuf>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace crass {

namespace {

namespace fs = std::filesystem;

// --- temporary files the signal handler removes --------------------------------
//
// A fixed table, so that the handler touches no allocator and no lock: a slot is
// free (0), being filled (1) or holds a path to unlink (2).
constexpr std::size_t kSlots = 64;
constexpr std::size_t kSlotPath = 4096;
std::array<std::atomic<int>, kSlots> slot_state{};
std::array<std::array<char, kSlotPath>, kSlots> slot_path{};

void
removeRegisteredAndReraise(int signal_number)
{
  for (std::size_t s = 0; s < kSlots; ++s)
    if (slot_state[s].load() == 2)
      ::unlink(slot_path[s].data());
  // Default action again, then the same signal: the exit status tells the parent
  // that we were interrupted.
  struct sigaction restore {};
  restore.sa_handler = SIG_DFL;
  sigemptyset(&restore.sa_mask);
  ::sigaction(signal_number, &restore, nullptr);
  ::raise(signal_number);
}

/// Puts our handler on the signals that still have their default action. Checked on
/// every write, not once: a program may reset a signal later (a forked child does).
void
installHandler()
{
  for (int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction current {};
    if (::sigaction(signal_number, nullptr, &current) != 0)
      continue;
    // A program with its own handler, or one that ignores the signal, keeps it.
    if ((current.sa_flags & SA_SIGINFO) || current.sa_handler != SIG_DFL)
      continue;
    struct sigaction ours {};
    ours.sa_handler = removeRegisteredAndReraise;
    sigemptyset(&ours.sa_mask);
    ::sigaction(signal_number, &ours, nullptr);
  }
}

/// Registers a temporary path for the signal handler for its lifetime.
class Registration {
public:
  explicit Registration(const std::string& path)
  {
    installHandler();
    if (path.size() + 1 > kSlotPath)
      return;
    for (std::size_t s = 0; s < kSlots; ++s) {
      int expected = 0;
      if (slot_state[s].compare_exchange_strong(expected, 1)) {
        std::memcpy(slot_path[s].data(), path.c_str(), path.size() + 1);
        slot_state[s].store(2);
        slot_ = static_cast<int>(s);
        return;
      }
    }
  }
  ~Registration()
  {
    if (slot_ >= 0) {
      slot_state[static_cast<std::size_t>(slot_)].store(1);
      slot_state[static_cast<std::size_t>(slot_)].store(0);
    }
  }
  Registration(const Registration&) = delete;
  Registration&
  operator=(const Registration&) = delete;

private:
  int slot_ = -1;
};

// --- an ostream over a file descriptor, so that the file can be fsynced --------

class DescriptorBuffer : public std::streambuf {
public:
  explicit DescriptorBuffer(int fd) : fd_(fd) { setp(buffer_.data(), buffer_.data() + buffer_.size()); }

  /// errno of the first failed write, 0 when all went well.
  int
  error() const
  {
    return error_;
  }

protected:
  int_type
  overflow(int_type c) override
  {
    if (!drain())
      return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }

  int
  sync() override
  {
    return drain() ? 0 : -1;
  }

private:
  bool
  drain()
  {
    const char* p = pbase();
    std::size_t left = static_cast<std::size_t>(pptr() - pbase());
    while (left > 0) {
      const ssize_t done = ::write(fd_, p, left);
      if (done < 0) {
        if (errno == EINTR)
          continue;
        error_ = errno;
        return false;
      }
      p += done;
      left -= static_cast<std::size_t>(done);
    }
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return true;
  }

  int fd_;
  int error_ = 0;
  std::array<char, 1 << 16> buffer_{};
};

struct Descriptor {
  int fd = -1;
  ~Descriptor()
  {
    if (fd >= 0)
      ::close(fd);
  }
  int
  release()
  {
    const int out = fd;
    fd = -1;
    return out;
  }
};

constexpr const char* kPrefix = ".crass-";
constexpr const char* kSuffix = ".tmp";

/// The pid in a temporary name, or 0 when `name` is not one.
long
temporaryPid(const std::string& name)
{
  const std::size_t prefix = std::strlen(kPrefix), suffix = std::strlen(kSuffix);
  if (name.size() < prefix + suffix + 3 || name.compare(0, prefix, kPrefix) != 0 ||
      name.compare(name.size() - suffix, suffix, kSuffix) != 0)
    return 0;
  const std::string middle = name.substr(prefix, name.size() - prefix - suffix);
  const std::size_t dash = middle.find('-');
  if (dash == 0 || dash == std::string::npos || dash + 1 == middle.size() || dash > 10)
    return 0;
  for (std::size_t k = 0; k < middle.size(); ++k)
    if (k != dash && !std::isalnum(static_cast<unsigned char>(middle[k])))
      return 0;
  for (std::size_t k = 0; k < dash; ++k)
    if (!std::isdigit(static_cast<unsigned char>(middle[k])))
      return 0;
  return std::stol(middle.substr(0, dash));
}

std::string
errnoText(int error)
{
  return std::strerror(error);
}

std::string
directoryOf(const fs::path& target)
{
  return target.parent_path().empty() ? std::string(".") : target.parent_path().string();
}

void
writeToStdout(const std::function<void(std::ostream&)>& write)
{
  DescriptorBuffer buffer(STDOUT_FILENO);
  std::ostream out(&buffer);
  write(out);
  out.flush();
  if (!out || buffer.error() != 0)
    throw IoError("standard output: write failed: " + errnoText(buffer.error() != 0 ? buffer.error() : EIO));
}

} // namespace

bool
isTemporaryName(const std::string& name)
{
  return temporaryPid(name) > 0;
}

std::size_t
removeStaleTemporaries(const std::string& directory)
{
  std::size_t removed = 0;
  DIR* dir = ::opendir(directory.empty() ? "." : directory.c_str());
  if (!dir)
    return 0;
  while (const dirent* entry = ::readdir(dir)) {
    const long pid = temporaryPid(entry->d_name);
    if (pid <= 0 || pid == static_cast<long>(::getpid()))
      continue;
    // kill(pid, 0) fails with ESRCH only when no such process exists.
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH)
      continue;
    const std::string path = (fs::path(directory.empty() ? "." : directory) / entry->d_name).string();
    if (::unlink(path.c_str()) == 0)
      ++removed;
  }
  ::closedir(dir);
  return removed;
}

void
writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write)
{
  if (path == kStdoutPath) {
    writeToStdout(write);
    return;
  }
  if (path.empty())
    throw IoError("empty output path");
  const fs::path target(path);
  const std::string directory = directoryOf(target);
  removeStaleTemporaries(directory);

  // The mode the file will have: the existing output's, else 0666 less the umask
  // (open applies it).
  struct stat existing {};
  const bool replaces = ::stat(path.c_str(), &existing) == 0;
  if (replaces && S_ISDIR(existing.st_mode))
    throw IoError(path, "is a directory");

  static std::atomic<unsigned long> serial{0};
  std::mt19937_64 random(static_cast<std::uint64_t>(::getpid()) * 0x9e3779b97f4a7c15ull ^ (serial++ << 20) ^
                         static_cast<std::uint64_t>(::time(nullptr)));
  static constexpr char kAlphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  Descriptor file;
  std::string temporary;
  for (int attempt = 0; attempt < 100 && file.fd < 0; ++attempt) {
    std::string name = std::string(kPrefix) + std::to_string(::getpid()) + "-";
    for (int k = 0; k < 6; ++k)
      name += kAlphabet[random() % (sizeof(kAlphabet) - 1)];
    name += kSuffix;
    temporary = (fs::path(directory) / name).string();
    file.fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (file.fd < 0 && errno != EEXIST) {
      const int error = errno;
      if (error == ENOENT)
        throw IoError(path, "the output directory " + directory + " does not exist");
      if (error == EACCES || error == EROFS || error == EPERM)
        throw IoError(path, "the output directory " + directory + " is not writable (" + errnoText(error) + ")");
      throw IoError(path, "cannot create a temporary file in " + directory + ": " + errnoText(error));
    }
  }
  if (file.fd < 0)
    throw IoError(path, "cannot create a temporary file in " + directory);

  const Registration registration(temporary);
  try {
    if (replaces && ::fchmod(file.fd, existing.st_mode & 07777) != 0)
      throw IoError(path, "cannot keep the file's mode: " + errnoText(errno));
    {
      DescriptorBuffer buffer(file.fd);
      std::ostream out(&buffer);
      write(out);
      out.flush();
      if (!out || buffer.error() != 0)
        throw IoError(path, "write failed: " + errnoText(buffer.error() != 0 ? buffer.error() : EIO));
    }
    if (::fsync(file.fd) != 0)
      throw IoError(path, "fsync failed: " + errnoText(errno));
    if (::close(file.release()) != 0)
      throw IoError(path, "close failed: " + errnoText(errno));
    if (::rename(temporary.c_str(), path.c_str()) != 0)
      throw IoError(path, "cannot rename the temporary file: " + errnoText(errno));
  }
  catch (...) {
    ::unlink(temporary.c_str());
    throw;
  }
  // The rename is durable once the directory is on disk too.
  Descriptor dir{::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)};
  if (dir.fd >= 0)
    ::fsync(dir.fd);
}

} // namespace crass
