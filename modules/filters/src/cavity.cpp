#include <crass/filters/cavity.h>

namespace crass {

std::vector<pcl::PointIndices>
toPointIndices(const std::vector<Cavity>& cavities)
{
  std::vector<pcl::PointIndices> out;
  out.reserve(cavities.size());
  for (const Cavity& c : cavities) {
    pcl::PointIndices pi;
    pi.indices = c.boundary;
    out.push_back(std::move(pi));
  }
  return out;
}

const char*
toString(CavityStatus status)
{
  switch (status) {
  case CavityStatus::Filled: return "filled";
  case CavityStatus::Open: return "open";
  case CavityStatus::OuterRim: return "outer_rim";
  case CavityStatus::Opening: return "opening";
  case CavityStatus::TooLarge: return "too_large";
  case CavityStatus::NotHeightField: return "not_height_field";
  case CavityStatus::Covered: return "covered";
  case CavityStatus::TooFewPoints: return "too_few_points";
  case CavityStatus::FitFailed: return "fit_failed";
  case CavityStatus::NoSamples: return "no_samples";
  case CavityStatus::Skipped: return "skipped";
  case CavityStatus::NotAssessed: return "not_assessed";
  }
  return "unknown";
}

const char*
toString(CavityKind kind)
{
  switch (kind) {
  case CavityKind::Hole: return "hole";
  case CavityKind::SamplingGap: return "sampling_gap";
  case CavityKind::OuterRim: return "outer_rim";
  case CavityKind::Opening: return "opening";
  case CavityKind::OpenFragment: return "open_fragment";
  }
  return "unknown";
}

} // namespace crass
