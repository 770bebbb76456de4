#include <crass/io/atomic_file.h>

#include <atomic>
#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace crass {

void
writeFileAtomically(const std::string& path,
                    const std::function<void(std::ostream&)>& write)
{
  namespace fs = std::filesystem;
  const fs::path target(path);
  // Same directory, so the rename is atomic; the pid and a per-process counter keep
  // parallel writers (processes or threads) apart.
  static std::atomic<unsigned long> serial{0};
  const fs::path temporary =
      target.parent_path() /
      ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()) + "." +
       std::to_string(serial++));
  std::error_code ignored;
  try {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
      throw IoError(
          path + ": cannot create a temporary file in " +
          (target.parent_path().empty() ? fs::path(".") : target.parent_path())
              .string());
    write(out);
    out.flush();
    if (!out)
      throw IoError(path + ": write failed (disk full?)");
    out.close();
    std::error_code error;
    fs::rename(temporary, target, error);
    if (error)
      throw IoError(path + ": cannot rename the temporary file: " + error.message());
  }
  catch (...) {
    fs::remove(temporary, ignored);
    throw;
  }
}

} // namespace crass
