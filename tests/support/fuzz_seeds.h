#pragma once

// Valid seed files for the mutation tests (tests/pipeline/test_mutation_fuzz.cpp) and
// the libFuzzer corpus (fuzz/make_corpus.cpp): small clouds in every format crass
// reads, and configurations, generated here so that nothing binary is committed for
// the suite.

#include <crass/io/cloud_io.h>
#include <crass/pipeline/config.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace crass::test {

struct Seed {
  std::string name; ///< file name with the extension that picks the reader
  std::string content;
};

/// A 6 x 5 grid with normals, colours and cavity labels, written by crass's writers
/// in every encoding they have, plus hand-written variants the writers never produce.
inline std::vector<Seed>
fuzzSeeds(const std::string& scratch_dir)
{
  pcl::PointCloud<pcl::PointXYZRGBNormal> cloud;
  std::vector<int> labels;
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 6; ++x) {
      pcl::PointXYZRGBNormal p;
      p.x = 0.5f * float(x);
      p.y = 0.5f * float(y);
      p.z = 0.01f * float(x * y);
      p.normal_x = 0.0f;
      p.normal_y = 0.0f;
      p.normal_z = 1.0f;
      p.curvature = 0.0f;
      p.r = static_cast<std::uint8_t>(40 * x);
      p.g = static_cast<std::uint8_t>(50 * y);
      p.b = 7;
      p.a = 255;
      cloud.push_back(p);
      labels.push_back((x + y) % 3 - 1);
    }
  const auto read = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  std::vector<Seed> seeds;
  const auto written = [&](const std::string& name, bool binary, bool colour) {
    SaveOptions options;
    options.binary = binary;
    options.colour = colour;
    options.cavity = name.find(".obj") == std::string::npos ? &labels : nullptr;
    const std::string path = scratch_dir + "/" + name;
    saveCloud(path, cloud, options);
    seeds.push_back({name, read(path)});
  };
  written("binary.ply", true, true);
  written("ascii.ply", false, false);
  written("binary.pcd", true, true);
  written("ascii.pcd", false, true);
  written("points.obj", false, true);
  written("points.xyz", false, false);
  seeds.push_back(
      {"big_endian.ply", std::string("ply\nformat binary_big_endian 1.0\nelement vertex 2\nproperty float x\n"
                                     "property float y\nproperty float z\nproperty list uchar int idx\n"
                                     "element face 0\nproperty list uchar int vertex_indices\nend_header\n") +
                             std::string("\x3f\x80\x00\x00\x40\x00\x00\x00\x40\x40\x00\x00\x01\x00\x00\x00\x05"
                                         "\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00",
                                         30)});
  seeds.push_back({"columns.xyz", "# x y z nx ny nz cavity\n1 2 3 0 0 1 -1\n4,5,6,0,0,1,2\n\n7 8 9 0 1 0 0\n"});
  seeds.push_back({"mesh.obj", "# a face\nv 0 0 0\nv 1 0 0 0.5 0.5 0.5\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n"});
  seeds.push_back({"config.yaml", defaultConfigText()});
  seeds.push_back(
      {"small.yaml",
       "amd:\n  sample_size: 100\n  seed: 3\noutputs:\n  cloud: \"{stem}_x.ply\"\npipeline:\n"
       "  - stage: smoothing\n    radius: 2 amd\n  - stage: fill\n    degree: 3\n"
       "cavities:\n  - id: 1\n    degree: [4, 4]\n  - sphere: {centre: [1, 2, 3], radius: 6}\n    skip: true\n"});
  return seeds;
}

} // namespace crass::test
