// Real scans from ../shared/data (see its SOURCES.md), read in place, never copied.
#include "fixtures.h"

#include <crass/io/cloud_io.h>

#include <array>

using namespace test_io;

namespace {

struct RealFile {
  const char* name;
  std::size_t points;
  const char* format;
  bool normals;
  std::array<float, 3> min, max; // the bounding box SOURCES.md lists
};

const RealFile real_files[] = {
    {"igea.ply",
     134345,
     "ply binary_little_endian",
     false,
     {-0.0346f, -0.0497f, -0.0495f},
     {0.0346f, 0.0497f, 0.0495f}},
    {"stanford_bunny_zipper.ply",
     35947,
     "ply ascii",
     false,
     {-0.0947f, 0.0330f, -0.0619f},
     {0.0610f, 0.1873f, 0.0588f}},
    {"stanford_bunny_rangescan_bun000.ply",
     40256,
     "ply ascii",
     false,
     {-0.0948f, 0.0357f, -0.0587f},
     {0.0610f, 0.1879f, 0.0587f}},
    {"flame_head_scan.obj", 47653, "obj", false, {-0.1296f, -0.2000f, -0.1274f}, {0.1267f, 0.1330f, 0.0988f}},
    {"nefertiti_lowres.obj", 35002, "obj", false, {-119.35f, -247.28f, -181.36f}, {119.38f, 247.38f, 181.24f}},
    {"smplx_neutral_body.obj", 10475, "obj", true, {-0.819f, 0.000f, -0.152f}, {0.819f, 1.721f, 0.142f}},
    {"bps_fullbody_scan_10k.ply",
     10000,
     "ply binary_little_endian",
     false,
     {-0.936f, -1.255f, -0.133f},
     {0.947f, 0.568f, 0.173f}},
};

} // namespace

TEST_CASE("the real scans in shared/data load with their listed point counts", "[shared_data]")
{
  const std::string dir = sharedDataDir();
  if (dir.empty()) {
    WARN("shared data folder not found (set CRASS_SHARED_DATA to point at it): "
         "skipping the real scans");
    return;
  }
  for (const RealFile& file : real_files) {
    const std::string path = dir + "/" + file.name;
    if (!std::filesystem::exists(path)) {
      WARN(path << " is missing: skipped");
      continue;
    }
    INFO(file.name);
    const crass::LoadedCloud loaded = crass::loadCloud(path);
    REQUIRE(loaded.cloud);
    CHECK(loaded.cloud->size() == file.points);
    CHECK(loaded.format == file.format);
    CHECK(loaded.has_normals == file.normals);
    CHECK_FALSE(loaded.has_colour);
    CHECK(loaded.cavity.empty());
    std::array<float, 3> low{1e30f, 1e30f, 1e30f}, high{-1e30f, -1e30f, -1e30f};
    std::size_t finite = 0;
    for (const auto& p : *loaded.cloud) {
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
        ++finite;
      const float v[3] = {p.x, p.y, p.z};
      for (int k = 0; k < 3; ++k) {
        low[k] = std::min(low[k], v[k]);
        high[k] = std::max(high[k], v[k]);
      }
    }
    CHECK(finite == loaded.cloud->size());
    CHECK(loaded.cloud->is_dense);
    for (int k = 0; k < 3; ++k) {
      const float tolerance = 0.002f * (file.max[k] - file.min[k]) + 1e-4f * std::fabs(file.max[k]);
      CHECK(low[k] == Approx(file.min[k]).margin(tolerance));
      CHECK(high[k] == Approx(file.max[k]).margin(tolerance));
    }
  }
}

TEST_CASE("SMPL-X normals come from the faces and agree with the surface", "[shared_data]")
{
  const std::string dir = sharedDataDir();
  if (dir.empty()) {
    WARN("shared data folder not found (set CRASS_SHARED_DATA to point at it): "
         "skipping");
    return;
  }
  const std::string path = dir + "/smplx_neutral_body.obj";
  if (!std::filesystem::exists(path)) {
    WARN(path << " is missing: skipped");
    return;
  }
  const crass::LoadedCloud loaded = crass::loadCloud(path);
  REQUIRE(loaded.has_normals);
  for (const auto& p : *loaded.cloud) {
    REQUIRE(std::isfinite(p.normal_x));
    REQUIRE(std::fabs(std::sqrt(p.normal_x * p.normal_x + p.normal_y * p.normal_y + p.normal_z * p.normal_z) - 1.0f) <
            1e-3f);
  }
  // Compare with the geometric normal of every triangle (the file's vn order differs
  // from its v order, so pairing by index would give a mean near 0.1).
  std::istringstream text(readBytes(path));
  std::string line;
  double sum = 0.0;
  std::size_t corners = 0;
  const auto& cloud = *loaded.cloud;
  while (std::getline(text, line)) {
    if (line.rfind("f ", 0) != 0)
      continue;
    std::istringstream face(line.substr(2));
    std::string corner;
    std::vector<std::size_t> index;
    while (face >> corner)
      index.push_back(std::stoul(corner.substr(0, corner.find('/'))) - 1);
    REQUIRE(index.size() >= 3);
    const Eigen::Vector3f a = cloud[index[0]].getVector3fMap(), b = cloud[index[1]].getVector3fMap(),
                          c = cloud[index[2]].getVector3fMap();
    const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
    for (std::size_t k : index) {
      sum += n.dot(cloud[k].getNormalVector3fMap());
      ++corners;
    }
  }
  CHECK(corners == 62724);
  CHECK(sum / double(corners) > 0.9);
}
