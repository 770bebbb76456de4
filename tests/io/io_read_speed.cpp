// Not a test: times loadCloud on a generated binary PLY with normals.
// Usage: io_read_speed [points = 1000000] [runs = 5] [directory = /tmp]
#include <crass/io/cloud_io.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

int
main(int argc, char** argv)
{
  const std::size_t points = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1000000;
  const int runs = argc > 2 ? std::atoi(argv[2]) : 5;
  const std::string dir = argc > 3 ? argv[3] : std::filesystem::temp_directory_path().string();
  pcl::PointCloud<pcl::PointXYZRGBNormal> cloud;
  cloud.resize(points);
  for (std::size_t i = 0; i < points; ++i) {
    auto& p = cloud[i];
    p.x = float(i % 1000);
    p.y = float(i / 1000);
    p.z = float(i % 7) * 0.25f;
    p.normal_x = p.normal_y = 0.0f;
    p.normal_z = 1.0f;
  }
  try {
    for (const char* name : {"crass_io_speed.ply", "crass_io_speed.pcd", "crass_io_speed_ascii.ply"}) {
      const std::string path = dir + "/" + name;
      crass::SaveOptions options;
      options.binary = std::string(name).find("ascii") == std::string::npos;
      auto start = std::chrono::steady_clock::now();
      crass::saveCloud(path, cloud, options);
      const double write_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                                  .count();
      double best = 1e30;
      std::size_t loaded = 0;
      for (int run = 0; run < runs; ++run) {
        start = std::chrono::steady_clock::now();
        const crass::LoadedCloud result = crass::loadCloud(path);
        best = std::min(best,
                        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        loaded = result.cloud->size();
      }
      const double megabytes = double(std::filesystem::file_size(path)) / 1e6;
      std::printf("%-26s %zu points, %.1f MB: write %.1f ms, read best of %d %.1f ms "
                  "(%.0f MB/s, %.1f Mpoints/s)\n",
                  name, loaded, megabytes, write_ms, runs, best, megabytes / best * 1e3, double(loaded) / best / 1e3);
      std::filesystem::remove(path);
    }
  }
  catch (const crass::IoError& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 1;
  }
  return 0;
}
