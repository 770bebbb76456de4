// Eigen's aligned allocator must be plain malloc/free in crass, as it is in Debian's
// PCL (built without the sanitizers): memory crosses the library boundary both ways
// (a cloud's points vector allocated in libpcl_* and freed by inline code compiled in
// crass, and back). Eigen switches to its hand-made allocator under AddressSanitizer,
// which frees through a pointer stored before the block; cmake/CrassTargets.cmake
// defines EIGEN_MALLOC_ALREADY_ALIGNED=1 for the sanitizer build. Without it the
// frees below are a heap-buffer-overflow and a bad free under ASan.

#include <Eigen/Core>

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdlib>
#include <cstring>

TEST_CASE("Eigen's aligned allocator is malloc and free, as in PCL", "[eigen]")
{
  CHECK(EIGEN_MALLOC_ALREADY_ALIGNED == 1);
  CHECK(EIGEN_DEFAULT_ALIGN_BYTES == 16);

  // Allocated by malloc (as PCL's library code does), freed by Eigen in crass.
  void* from_malloc = std::malloc(64);
  REQUIRE(from_malloc != nullptr);
  std::memset(from_malloc, 0, 64);
  Eigen::internal::aligned_free(from_malloc);

  // Allocated by Eigen in crass, freed by free (as PCL's library code does).
  void* from_eigen = Eigen::internal::aligned_malloc(64);
  REQUIRE(from_eigen != nullptr);
  CHECK(reinterpret_cast<std::uintptr_t>(from_eigen) % 16 == 0);
  std::memset(from_eigen, 0, 64);
  std::free(from_eigen);
}
