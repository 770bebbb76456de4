#include <crass/filters/cavity.h>

namespace crass {

const char*
toString(CavityStatus status)
{
  switch (status) {
  case CavityStatus::Filled: return "filled";
  case CavityStatus::Open: return "open";
  case CavityStatus::TooLarge: return "too_large";
  case CavityStatus::NotHeightField: return "not_height_field";
  case CavityStatus::Covered: return "covered";
  case CavityStatus::TooFewPoints: return "too_few_points";
  case CavityStatus::FitFailed: return "fit_failed";
  case CavityStatus::NoSamples: return "no_samples";
  case CavityStatus::Skipped: return "skipped";
  }
  return "unknown";
}

} // namespace crass
