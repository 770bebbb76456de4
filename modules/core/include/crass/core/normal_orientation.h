#pragma once

#include <crass/core/spanning_tree.h>

#include <Eigen/Core>
#include <Eigen/Geometry> // cross

#include <cstdint>
#include <vector>

namespace crass {

/// Hoppe's weight of the edge between two unit normals, 1 - |a . b|, in a form that
/// keeps float precision: |a x b|^2 = (1 - |c|)(1 + |c|) orders the edges the same way,
/// and nearly parallel normals (most edges of a scan) no longer tie.
inline float
normalEdgeWeight(const Eigen::Vector3f& a, const Eigen::Vector3f& b)
{
  return a.cross(b).squaredNorm();
}

/// Gives every vertex the sign of its parent in `forest`: a child whose normal points
/// against its parent's is flipped, parents before children (`forest.order`).
void
orientAlongForest(const SpanningForest& forest, std::vector<Eigen::Vector3f>& normals);

/// Spreads the signs of the `seed` vertices (already oriented by the caller) over the
/// tree edges of `forest`, breadth first with the seeds in vertex order: each vertex
/// reached from a neighbour is flipped to agree with it. Returns, per vertex, whether it
/// was reached (seeds included); vertices of trees without a seed keep their sign.
std::vector<unsigned char>
spreadAlongForest(const SpanningForest& forest,
                  const std::vector<unsigned char>& seed,
                  std::vector<Eigen::Vector3f>& normals);

/// The components of `forest` renumbered 0, 1, ... over the vertices `keep` marks, in
/// vertex order (-1 for the others), and their count.
std::vector<std::int32_t>
renumberComponents(const SpanningForest& forest, const std::vector<unsigned char>& keep, std::size_t& count);

} // namespace crass
