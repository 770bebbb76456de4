#include <crass/assess/assessment.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace crass {

double
AnalyticSurface::signedDistance(const Eigen::Vector3d& p) const
{
  switch (kind) {
  case Kind::Sphere: return (p - centre).norm() - radius;
  case Kind::Plane: return normal.dot(p) - offset;
  case Kind::Cylinder: {
    const Eigen::Vector3d d = p - centre;
    return (d - d.dot(axis) * axis).norm() - radius;
  }
  case Kind::None: break;
  }
  return 0.0;
}

Eigen::Vector3d
AnalyticSurface::normalAt(const Eigen::Vector3d& p) const
{
  const Eigen::Vector3d d = p - centre;
  switch (kind) {
  case Kind::Sphere: return d.normalized();
  case Kind::Cylinder: return (d - d.dot(axis) * axis).normalized();
  case Kind::Plane:
  case Kind::None: break;
  }
  return normal;
}

std::string
AnalyticSurface::describe() const
{
  char text[160];
  switch (kind) {
  case Kind::Sphere:
    std::snprintf(text, sizeof text, "analytic sphere r=%g at (%g, %g, %g)", radius, centre.x(), centre.y(),
                  centre.z());
    return text;
  case Kind::Plane:
    std::snprintf(text, sizeof text, "analytic plane (%g, %g, %g) . x = %g", normal.x(), normal.y(), normal.z(),
                  offset);
    return text;
  case Kind::Cylinder:
    std::snprintf(text, sizeof text, "analytic cylinder r=%g, axis (%g, %g, %g) through (%g, %g, %g)", radius, axis.x(),
                  axis.y(), axis.z(), centre.x(), centre.y(), centre.z());
    return text;
  case Kind::None: break;
  }
  return "";
}

namespace {

std::vector<double>
parseNumbers(const std::string& text, const std::string& spec)
{
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || !end || *end != '\0' || !std::isfinite(v))
      throw std::invalid_argument("bad number '" + item + "' in analytic surface '" + spec + "'");
    out.push_back(v);
  }
  return out;
}

} // namespace

AnalyticSurface
parseAnalyticSurface(const std::string& spec)
{
  AnalyticSurface s;
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  const std::string usage = " (sphere:R, sphere:R@x,y,z, sphere:x,y,z,R, cylinder:R, cylinder:R@x,y,z[,ax,ay,az], "
                            "cylinder:x,y,z,ax,ay,az,R, plane:z=H or plane:nx,ny,nz,d)";
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("analytic surface '" + spec + "' needs " + what + usage);
  };
  if (kind == "sphere" || kind == "cylinder") {
    const bool cylinder = kind == "cylinder";
    s.kind = cylinder ? AnalyticSurface::Kind::Cylinder : AnalyticSurface::Kind::Sphere;
    // Either "R[@point[,axis]]" or all numbers with the radius last.
    const auto at = rest.find('@');
    std::vector<double> place;
    if (at != std::string::npos) {
      const std::vector<double> r = parseNumbers(rest.substr(0, at), spec);
      if (r.size() != 1)
        fail("one radius before '@'");
      s.radius = r[0];
      place = parseNumbers(rest.substr(at + 1), spec);
    }
    else {
      place = parseNumbers(rest, spec);
      if (place.empty())
        fail("a radius");
      s.radius = place.back();
      place.pop_back();
    }
    if (!(s.radius > 0.0))
      fail("a positive radius");
    const bool fits = place.empty() || place.size() == 3 || (cylinder && place.size() == 6);
    if (!fits)
      fail(cylinder ? "a point on the axis x,y,z and optionally the axis ax,ay,az" : "a centre x,y,z");
    if (place.size() >= 3)
      s.centre = Eigen::Vector3d(place[0], place[1], place[2]);
    if (place.size() == 6) {
      const Eigen::Vector3d axis(place[3], place[4], place[5]);
      if (axis.norm() < 1e-12)
        fail("a non-zero axis");
      s.axis = axis.normalized();
    }
    return s;
  }
  if (kind == "plane") {
    s.kind = AnalyticSurface::Kind::Plane;
    if (rest.rfind("z=", 0) == 0) {
      const std::vector<double> h = parseNumbers(rest.substr(2), spec);
      if (h.size() != 1)
        fail("one height");
      s.offset = h[0];
      return s;
    }
    const std::vector<double> v = parseNumbers(rest, spec);
    const Eigen::Vector3d n = v.size() == 4 ? Eigen::Vector3d(v[0], v[1], v[2]) : Eigen::Vector3d::Zero();
    if (v.size() != 4 || n.norm() < 1e-12)
      fail("a normal and an offset");
    s.normal = n.normalized();
    s.offset = v[3] / n.norm();
    return s;
  }
  throw std::invalid_argument("unknown analytic surface '" + spec + "'" + usage);
}

} // namespace crass
