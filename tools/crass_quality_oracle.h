#pragma once

// crass-quality: the oracle of issues 9 and 10. A cut cavity refilled with fresh
// samples of the true surface, taken the way the scan itself was sampled, scores the
// coverage, density and paper metric that no fill can beat by more than chance: the
// floor a fill's numbers are read against.

#include <crass/assess/artificial_cavities.h>
#include <crass/assess/assessment_mesh.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace crass::quality {

/// The AMD of `cloud`'s finite points, estimated as `crass fill` does.
double
estimateAmdOf(const pcl::PointCloud<pcl::PointNormal>& cloud);

/// Random points on the triangles of a mesh (uniform by area, seeded) that lie near a
/// cavity (within its reach plus `margin` of its centre), kept at least `spacing` apart
/// in the order drawn, each with its triangle's unit normal (turned to agree with the
/// mesh's vertex normals where the vertices have them), or with `smooth` the vertex
/// normals interpolated where all three have one.
pcl::PointCloud<pcl::PointNormal>
sampleMeshNear(const pcl::PointCloud<pcl::PointNormal>& vertices,
               const std::vector<MeshTriangle>& triangles,
               const std::vector<ArtificialCavity>& cavities,
               double spacing,
               double margin,
               std::uint64_t seed,
               bool smooth = false);

/// The whole mesh sampled as `sampleMeshNear` does with `smooth` normals, at the
/// spacing that gives about `count` points (a scanner's dense cloud of a mesh: the
/// positions on the faces, the normals as smooth as the vertex normals allow).
pcl::PointCloud<pcl::PointNormal>
sampleMesh(const pcl::PointCloud<pcl::PointNormal>& vertices,
           const std::vector<MeshTriangle>& triangles,
           std::size_t count,
           std::uint64_t seed);

/// `sampleMeshNear` at the spacing that gives the samples the average minimum distance
/// `amd` (a first draw at `amd` measures the ratio, a second one corrects it).
pcl::PointCloud<pcl::PointNormal>
sampleMeshLike(const pcl::PointCloud<pcl::PointNormal>& vertices,
               const std::vector<MeshTriangle>& triangles,
               const std::vector<ArtificialCavity>& cavities,
               double amd,
               std::uint64_t seed,
               bool smooth = false);

/// `cloud` turned by `angle` (radians) about the line through `point` along the unit
/// `axis` and moved by `shift` along it, normals turned too: on a sphere round `point`
/// or a cylinder round that line, fresh samples of the same surface.
pcl::PointCloud<pcl::PointNormal>
turnedAbout(const pcl::PointCloud<pcl::PointNormal>& cloud,
            const Eigen::Vector3d& point,
            const Eigen::Vector3d& axis,
            double angle,
            double shift);

} // namespace crass::quality
