#include "cloud_writers.h"
#include "file_buffer.h"
#include "mesh_readers.h"
#include "point_fields.h"
#include "read_error.h"
#include "text_scan.h"

#include <crass/io/atomic_file.h>
#include <crass/io/cloud_io.h>
#include <crass/io/obj_io.h>

#include <algorithm>
#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace crass {

namespace {

using detail::LineCursor;
using detail::Point;
using detail::Tokens;

using detail::failAt;

/// A face corner whose indices could not be checked when it was read (it points past
/// the vertices or normals read so far).
struct DeferredCorner {
  long long vertex;
  long long normal;
  std::size_t line;
};

/// Resolves an OBJ index (1-based, or negative from the current end) to 0-based.
bool
resolveIndex(std::string_view token, std::size_t count, long long& index)
{
  std::uint64_t positive = 0;
  if (detail::parseCount(token, positive)) {
    if (positive == 0 || positive > static_cast<std::uint64_t>(INT64_MAX))
      return false;
    index = static_cast<long long>(positive) - 1;
    return true;
  }
  long long value = 0;
  if (token.empty() || token[0] != '-' || !detail::parseNumber(token, value) || value >= 0 ||
      token.find_first_of(".eE") != std::string_view::npos)
    return false;
  index = static_cast<long long>(count) + value;
  return index >= 0;
}

/// Reads the vertices and, when `triangles` is given, the faces' vertex indices
/// (0-based, checked at the end since a face may name a vertex defined later).
LoadedCloud
readObj(const std::string& path,
        std::vector<std::array<long long, 3>>* triangles = nullptr,
        std::vector<std::size_t>* triangle_lines = nullptr)
{
  const detail::FileBuffer file(path);
  const std::string_view data = file.view();
  if (data.empty())
    throw IoError(path, "empty file");
  if (data.find('\0') != std::string_view::npos)
    throw IoError(path, "binary data (a NUL byte), not an OBJ file");

  LoadedCloud out;
  out.cloud.reset(new pcl::PointCloud<Point>);
  auto& points = out.cloud->points;
  std::vector<std::array<float, 3>> normals;
  std::vector<long long> normal_of; // per vertex: the face-given normal, or -1
  std::vector<DeferredCorner> deferred;
  std::vector<long long> corners;
  bool face_normals = false;
  std::size_t coloured = 0;
  const Point start = detail::defaultPoint();

  LineCursor lines(data);
  std::string_view line, key, token;
  float values[7];
  while (lines.next(line)) {
    Tokens tokens(line);
    if (!tokens.next(key))
      continue;
    const std::size_t number = lines.lineNumber();
    if (key == "v") {
      int count = 0;
      while (tokens.next(token)) {
        if (count == 7)
          failAt(path, number, "a 'v' line has more than 7 values");
        if (!detail::parseNumber(token, values[count]))
          failAt(path, number, "bad number " + detail::quoted(token));
        ++count;
      }
      if (count < 3 || count == 5)
        failAt(path, number, "a 'v' line needs x y z [w] or x y z r g b, not " + std::to_string(count) + " values");
      Point p = start;
      p.x = values[0];
      p.y = values[1];
      p.z = values[2];
      if (count >= 6) {
        p.r = detail::colourChannel(values[3], true);
        p.g = detail::colourChannel(values[4], true);
        p.b = detail::colourChannel(values[5], true);
        ++coloured;
      }
      points.push_back(p);
      normal_of.push_back(-1);
    }
    else if (key == "vn") {
      std::array<float, 3> n{};
      for (float& component : n)
        if (!tokens.next(token) || !detail::parseNumber(token, component))
          failAt(path, number, "a 'vn' line needs three numbers");
      normals.push_back(n);
    }
    else if (key == "f") {
      corners.clear();
      while (tokens.next(token)) {
        const std::size_t slash = token.find('/');
        long long vertex = 0;
        if (!resolveIndex(token.substr(0, slash), points.size(), vertex))
          failAt(path, number, "bad face vertex " + detail::quoted(token));
        corners.push_back(vertex);
        if (slash == std::string_view::npos)
          continue;
        const std::size_t second = token.find('/', slash + 1);
        if (second == std::string_view::npos || second + 1 == token.size())
          continue; // v/vt or v/vt/: no normal
        long long normal = 0;
        if (!resolveIndex(token.substr(second + 1), normals.size(), normal))
          failAt(path, number, "bad face normal index in " + detail::quoted(token));
        face_normals = true;
        if (static_cast<std::size_t>(vertex) < points.size() && static_cast<std::size_t>(normal) < normals.size()) {
          if (normal_of[static_cast<std::size_t>(vertex)] < 0)
            normal_of[static_cast<std::size_t>(vertex)] = normal;
        }
        else {
          deferred.push_back({vertex, normal, number});
        }
      }
      if (triangles) {
        if (corners.size() < 3)
          failAt(path, number, "a face needs at least 3 corners");
        detail::appendPolygon(corners, *triangles);
        triangle_lines->resize(triangles->size(), number);
      }
    }
  }
  if (triangles)
    for (std::size_t t = 0; t < triangles->size(); ++t)
      for (long long v : (*triangles)[t])
        if (static_cast<std::size_t>(v) >= points.size())
          failAt(path, (*triangle_lines)[t],
                 "face vertex " + std::to_string(v + 1) + " does not exist (" + std::to_string(points.size()) +
                     " vertices)");

  const std::size_t count = points.size();
  if (face_normals) {
    for (const DeferredCorner& corner : deferred) {
      if (static_cast<std::size_t>(corner.vertex) >= count)
        failAt(path, corner.line,
               "face vertex " + std::to_string(corner.vertex + 1) + " does not exist (" + std::to_string(count) +
                   " vertices)");
      if (static_cast<std::size_t>(corner.normal) >= normals.size())
        failAt(path, corner.line,
               "face normal " + std::to_string(corner.normal + 1) + " does not exist (" +
                   std::to_string(normals.size()) + " normals)");
      if (normal_of[static_cast<std::size_t>(corner.vertex)] < 0)
        normal_of[static_cast<std::size_t>(corner.vertex)] = corner.normal;
    }
    for (std::size_t i = 0; i < count; ++i)
      if (normal_of[i] >= 0) {
        const auto& n = normals[static_cast<std::size_t>(normal_of[i])];
        points[i].normal_x = n[0];
        points[i].normal_y = n[1];
        points[i].normal_z = n[2];
        out.has_normals = true;
      }
  }
  else if (count > 0 && normals.size() == count) {
    for (std::size_t i = 0; i < count; ++i) {
      points[i].normal_x = normals[i][0];
      points[i].normal_y = normals[i][1];
      points[i].normal_z = normals[i][2];
    }
    out.has_normals = true;
  }
  out.has_colour = count > 0 && coloured == count;
  if (!out.has_colour && coloured > 0)
    for (Point& p : points)
      p.r = p.g = p.b = 255;
  out.format = "obj";
  detail::finishCloud(*out.cloud, static_cast<std::uint32_t>(count), 1);
  return out;
}

void
writeObjFile(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud, const SaveOptions& options)
{
  writeFileAtomically(path, [&](std::ostream& out) {
    std::string text = "# written by crass: " + std::to_string(cloud.size()) + " vertices\n";
    if (options.cavity)
      text += "# crass cavity labels not stored in OBJ\n";
    constexpr std::size_t block = 65536;
    const auto flush = [&] {
      out.write(text.data(), static_cast<std::streamsize>(text.size()));
      text.clear();
    };
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const auto& p = cloud[i];
      text += 'v';
      for (float v : {p.x, p.y, p.z}) {
        text += ' ';
        detail::appendNumber(text, v);
      }
      if (options.colour)
        for (std::uint8_t c : {p.r, p.g, p.b}) {
          text += ' ';
          detail::appendNumber(text, static_cast<float>(c) / 255.0f);
        }
      text += '\n';
      if (i % block == block - 1)
        flush();
    }
    if (options.normals)
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        const auto& p = cloud[i];
        text += "vn";
        for (float v : {p.normal_x, p.normal_y, p.normal_z}) {
          text += ' ';
          detail::appendNumber(text, v);
        }
        text += '\n';
        if (i % block == block - 1)
          flush();
      }
    flush();
  });
}

} // namespace

LoadedMesh
detail::loadObjMesh(const std::string& path)
{
  LoadedMesh mesh;
  std::vector<std::array<long long, 3>> triangles;
  std::vector<std::size_t> lines;
  mesh.vertices = readObj(path, &triangles, &lines);
  mesh.triangles.reserve(triangles.size());
  for (const auto& t : triangles)
    mesh.triangles.push_back(
        {static_cast<std::uint32_t>(t[0]), static_cast<std::uint32_t>(t[1]), static_cast<std::uint32_t>(t[2])});
  return mesh;
}

LoadedCloud
loadObj(const std::string& path)
{
  return detail::guarded(path, [&] { return readObj(path); });
}

void
detail::writeObjCloud(const std::string& path,
                      const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud,
                      const SaveOptions& options)
{
  writeObjFile(path, cloud, options);
}

void
saveObj(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud, const SaveOptions& options)
{
  saveCloud(path, cloud, options, CloudFormat::Obj);
}

} // namespace crass
