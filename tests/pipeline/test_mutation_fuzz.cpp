// Seeded mutation fuzzing in the suite: thousands of byte flips, truncations and
// splices of valid PLY, PCD, OBJ, XYZ and YAML files; every reader and the config
// parser must either succeed or throw the project's own error type (IoError,
// ConfigError), within a memory bound. It runs in a forked child so that a crash or a
// runaway allocation fails this test instead of the whole suite.

#include "../support/fuzz_seeds.h"
#include "../support/temp_dir.h"

#include <crass/io/cloud_io.h>
#include <crass/io/mesh_io.h>
#include <crass/pipeline/config.h>
#include <crass/pipeline/errors.h>

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define CRASS_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CRASS_UNDER_ASAN 1
#endif
#endif

namespace {

/// One mutation step on `data`; `donors` supply splices.
void
mutate(std::string& data, const std::vector<crass::test::Seed>& donors, std::mt19937_64& random)
{
  const auto pick = [&](std::size_t n) { return n == 0 ? std::size_t(0) : std::size_t(random() % n); };
  // A table: clang-format would put one token a line.
  // clang-format off
  static const char* const tokens[] = {"-1", "0", "4294967295", "18446744073709551616", "nan", "inf", "1e39",
                                       "-3e38", "\n", " ", ",", "0,5", "end_header\n", "element vertex 1000000000\n",
                                       "property list uchar int x\n", "DATA binary_compressed\n", "POINTS 99999999\n",
                                       "{", "[", "]", "}", ":", "- ", "&a", "*a", "!!binary", "\t", "\r\n", "\x00"};
  // clang-format on
  switch (random() % 8) {
  case 0: // flip one byte
    if (!data.empty())
      data[pick(data.size())] = static_cast<char>(random());
    break;
  case 1: // flip one bit
    if (!data.empty())
      data[pick(data.size())] ^= static_cast<char>(1u << (random() % 8));
    break;
  case 2: // truncate
    data.resize(pick(data.size() + 1));
    break;
  case 3: { // delete a range
    const std::size_t at = pick(data.size() + 1);
    data.erase(at, pick(64));
    break;
  }
  case 4: { // duplicate a range
    const std::size_t at = pick(data.size() + 1);
    const std::string chunk = data.substr(at, pick(128));
    data.insert(pick(data.size() + 1), chunk);
    break;
  }
  case 5: { // splice a piece of another seed
    const std::string& donor = donors[pick(donors.size())].content;
    const std::size_t from = pick(donor.size() + 1);
    const std::string chunk = donor.substr(from, pick(256));
    const std::size_t at = pick(data.size() + 1);
    data.replace(at, pick(64), chunk);
    break;
  }
  case 6: { // an interesting token
    const char* token = tokens[pick(sizeof(tokens) / sizeof(tokens[0]))];
    data.insert(pick(data.size() + 1), token, std::max<std::size_t>(1, std::strlen(token)));
    break;
  }
  default: { // overwrite a digit with another number
    const std::size_t at = data.find_first_of("0123456789", pick(data.size() + 1));
    if (at != std::string::npos)
      data.replace(at, 1, std::to_string(random() % 100000000));
    break;
  }
  }
}

/// What the child shares with the parent: the case being run, and the counts.
struct Progress {
  long current = -1;
  long cases = 0, accepted = 0, rejected = 0;
  char failure[512] = {};
};

/// Runs every case; returns false with `progress.failure` set on the first wrong one.
bool
runCases(const std::vector<crass::test::Seed>& seeds, const std::string& dir, long per_seed, Progress& progress)
{
  std::mt19937_64 random(20261216);
  const std::string path_base = dir + "/case";
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    const crass::test::Seed& seed = seeds[s];
    const std::string extension = seed.name.substr(seed.name.rfind('.'));
    const std::string path = path_base + extension;
    for (long c = 0; c < per_seed; ++c) {
      progress.current = progress.cases;
      std::string data = seed.content;
      const int steps = 1 + static_cast<int>(random() % 4);
      for (int k = 0; k < steps; ++k)
        mutate(data, seeds, random);
      std::string wrong;
      try {
        if (extension == ".yaml")
          crass::parseConfig(data, "fuzz.yaml");
        else {
          std::ofstream(path, std::ios::binary | std::ios::trunc).write(data.data(), std::streamsize(data.size()));
          crass::loadCloud(path);
          if (extension == ".ply" || extension == ".obj")
            crass::loadMesh(path);
        }
        ++progress.accepted;
      }
      catch (const crass::IoError& e) {
        ++progress.rejected;
        // A small file never needs this much memory: an allocation sized by a header.
        if (std::strstr(e.what(), "out of memory"))
          wrong = std::string("IoError out of memory: ") + e.what();
      }
      catch (const crass::ConfigError&) {
        ++progress.rejected;
      }
      catch (const std::exception& e) {
        wrong = std::string("a foreign exception: ") + e.what();
      }
      catch (...) {
        wrong = "an exception of an unknown type";
      }
      ++progress.cases;
      if (!wrong.empty()) {
        std::snprintf(progress.failure, sizeof progress.failure, "seed %s, case %ld: %s", seed.name.c_str(), c,
                      wrong.c_str());
        std::ofstream(dir + "/failing" + extension, std::ios::binary).write(data.data(), std::streamsize(data.size()));
        return false;
      }
    }
  }
  return true;
}

} // namespace

TEST_CASE("mutated files: every reader and the config parser succeed or throw their own error", "[fuzz][io][config]")
{
  crass::test::TempDir dir("crass_fuzz");
  const std::vector<crass::test::Seed> seeds = crass::test::fuzzSeeds(dir.path().string());
  // The seeds themselves are valid.
  for (const crass::test::Seed& seed : seeds) {
    INFO(seed.name);
    if (seed.name.size() > 5 && seed.name.substr(seed.name.size() - 5) == ".yaml")
      CHECK_NOTHROW(crass::parseConfig(seed.content, seed.name));
    else {
      std::ofstream(dir.file(seed.name), std::ios::binary) << seed.content;
      CHECK_NOTHROW(crass::loadCloud(dir.file(seed.name)));
    }
  }

  constexpr long kPerSeed = 350; // 11 seeds: 3850 cases, a few seconds
  auto* progress = static_cast<Progress*>(
      ::mmap(nullptr, sizeof(Progress), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0));
  REQUIRE(progress != MAP_FAILED);
  new (progress) Progress;
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
#ifndef CRASS_UNDER_ASAN
    // The memory bound: 1 GiB of address space above what the process has now. A
    // reader that trusts a header's count and allocates for it fails the case. Under
    // AddressSanitizer (whose shadow memory reserves terabytes) ASan's own allocator
    // limit applies instead (ASAN_OPTIONS in .ci/run).
    long pages = 0;
    if (std::FILE* statm = std::fopen("/proc/self/statm", "r")) {
      if (std::fscanf(statm, "%ld", &pages) != 1)
        pages = 0;
      std::fclose(statm);
    }
    const rlim_t limit = rlim_t(pages) * rlim_t(::sysconf(_SC_PAGESIZE)) + (rlim_t(1) << 30);
    const struct rlimit bound {
      limit, limit
    };
    ::setrlimit(RLIMIT_AS, &bound);
#endif
    const bool ok = runCases(seeds, dir.path().string(), kPerSeed, *progress);
    ::_exit(ok ? 0 : 1);
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  INFO("cases " << progress->cases << " (accepted " << progress->accepted << ", rejected " << progress->rejected
                << "), current " << progress->current << "; " << progress->failure);
  CHECK(WIFEXITED(status));
  if (WIFSIGNALED(status))
    FAIL("the child died of signal " << WTERMSIG(status) << " in case " << progress->current);
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(progress->cases == kPerSeed * long(seeds.size()));
  // Mutations must reach both outcomes, or the test tests nothing.
  CHECK(progress->accepted > 100);
  CHECK(progress->rejected > 100);
  ::munmap(progress, sizeof(Progress));
}
