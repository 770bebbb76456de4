#pragma once

// Helpers shared by `crass synth`, `crass cut` and `crass assess`: number parsing
// and the assessment report as JSON.

#include <crass/assess/artificial_cavities.h>
#include <crass/assess/assessment.h>
#include <crass/assess/assessment_mesh.h>
#include <crass/assess/cavity_list.h>
#include <crass/io/json.h>
#include <crass/io/loaded_cloud.h>
#include <crass/io/point_conversion.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>
#include <vector>

namespace crass::cli {

/// A finite number; throws UsageError naming `what` otherwise.
double
parseNumber(const std::string& text, const std::string& what);
/// A whole number >= 0 (no upper limit beyond size_t); throws UsageError otherwise.
std::size_t
parseSize(const std::string& text, const std::string& what);
/// A length (crass::parseLength: a number in cloud units, or "<x>amd" / "<x> amd",
/// times `amd`); throws UsageError naming the option `what` otherwise.
double
parseLength(const std::string& text, double amd, const std::string& what);

/// A scan file's faces as triangles: its faces, or its range grid triangulated
/// (crass::rangeGridTriangles); `faces` says which ("faces", "range grid C x R").
struct ScanFaces {
  pcl::PointCloud<pcl::PointNormal> vertices;
  std::vector<MeshTriangle> triangles;
  std::string faces;
};
ScanFaces
loadScanFaces(const std::string& path);

/// The assessment as the JSON report of `crass assess`.
Json
assessmentJson(const Assessment& a);

/// The mesh assessment (`crass assess --mesh`) as JSON: totals and one object per loop.
Json
meshAssessmentJson(const MeshAssessment& m);

} // namespace crass::cli
