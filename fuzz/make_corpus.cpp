// Writes the seed corpus of the fuzz targets (fuzz/corpus/<target>/), the same valid
// files the suite's mutation test starts from (tests/support/fuzz_seeds.h):
//   build-fuzz/fuzz/crass-fuzz-corpus fuzz/corpus

#include "../tests/support/fuzz_seeds.h"

#include <filesystem>
#include <fstream>

int
main(int argc, char** argv)
{
  namespace fs = std::filesystem;
  if (argc != 2) {
    std::fprintf(stderr, "usage: crass-fuzz-corpus DIR\n");
    return 2;
  }
  const fs::path root = argv[1];
  const fs::path scratch = fs::temp_directory_path() / "crass-fuzz-corpus";
  fs::create_directories(scratch);
  for (const crass::test::Seed& seed : crass::test::fuzzSeeds(scratch.string())) {
    std::string target = fs::path(seed.name).extension().string().substr(1);
    if (target == "yaml")
      target = "config";
    fs::create_directories(root / target);
    std::ofstream(root / target / fs::path(seed.name).stem(), std::ios::binary) << seed.content;
    // The mesh target's first byte picks the format: even PLY, odd OBJ.
    if (target == "ply" || target == "obj") {
      fs::create_directories(root / "mesh");
      std::ofstream(root / "mesh" / (target + "_" + fs::path(seed.name).stem().string()), std::ios::binary)
          << (target == "ply" ? '\0' : '\1') << seed.content;
    }
  }
  fs::remove_all(scratch);
  return 0;
}
