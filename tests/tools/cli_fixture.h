#pragma once

// Runs the built `crass` binary in a fresh temporary directory and writes generated
// scans for it.

#include "../support/run_command.h"
#include "../support/temp_dir.h"

#include <crass/assess/artificial_cavities.h>
#include <crass/assess/synthetic.h>
#include <crass/io/cloud_io.h>

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>

namespace crass::test {

class Sandbox {
public:
  Sandbox() : temp_("crass_cli"), dir_(temp_.path()) {}

  std::string
  path(const std::string& name) const
  {
    return (dir_ / name).string();
  }

  bool
  exists(const std::string& name) const
  {
    return std::filesystem::exists(dir_ / name);
  }

  /// Runs `crass ARGS` inside the sandbox.
  CommandResult
  crass(const std::string& args) const
  {
    return runCommand("cd '" + dir_.string() + "' && '" CRASS_BINARY "' " + args);
  }

  void
  write(const std::string& name, const std::string& text) const
  {
    std::ofstream(path(name)) << text;
  }

private:
  TempDir temp_;
  std::filesystem::path dir_;
};

/// A sphere of `points` points at unit spacing with `holes` disc cavities.
inline pcl::PointCloud<pcl::PointXYZRGBNormal>::Ptr
scanWithHoles(std::size_t points, std::size_t holes, std::uint64_t seed)
{
  const double radius = sphereRadiusForSpacing(points, 1.0);
  const auto sphere = makeSphere(points, radius);
  const auto cavities = randomDiscCavities(sphere, holes, 4.0, 7.0, 14.0, seed);
  const CutResult cut = cutCavities(sphere, cavities);
  auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBNormal>>();
  for (const auto& p : cut.kept) {
    pcl::PointXYZRGBNormal q;
    q.getVector3fMap() = p.getVector3fMap();
    q.getNormalVector3fMap() = p.getNormalVector3fMap();
    q.curvature = 0.0f;
    q.r = 200;
    q.g = 150;
    q.b = 100;
    q.a = 255;
    out->push_back(q);
  }
  return out;
}

/// Writes a scan with the given fields.
inline void
writeScan(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud, bool normals = true)
{
  SaveOptions options;
  options.normals = normals;
  options.colour = false;
  saveCloud(path, cloud, options);
}

} // namespace crass::test
