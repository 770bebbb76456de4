#pragma once

// Part of crass::assess_plots (VTK), not of crass::assess.

#include <crass/assess/assessment.h>

#include <string>
#include <vector>

namespace crass {

/// How writeAssessmentPlots draws.
struct PlotParameters {
  /// Image size in pixels (maps keep their data's aspect within it).
  int width = 1000;
  int height = 750;
  /// Histogram bins between 0 and the largest error (the last bin also holds
  /// everything above the 99.5th percentile, so an outlier does not flatten it).
  int bins = 40;
  /// Size classes of the map's blobs (each a colour too), from 0 to the largest error.
  int classes = 6;
};

/// Draws, offscreen with VTK, the paper's figures for an assessment (Figs. 23-24,
/// 27-39): per cavity and overall, the error histogram (the paper's relative error and
/// the shape error side by side) and the map of the paper's error over the cavity's
/// local xy (overall: over the unrolled cloud), blobs whose size and colour grow with
/// the error. Writes into `directory` (created when missing) overall_histogram.png,
/// overall_map.png, cavity_<id>_histogram.png and cavity_<id>_map.png, and returns
/// their paths. Cavities without new points get no plots.
///
/// Debian's VTK 9.1 draws through X: without $DISPLAY a private Xvfb is started for the
/// call. Throws std::runtime_error when no display can be had, or a file not written.
///
/// \code
/// for (const std::string& png : crass::writeAssessmentPlots(assessment, "plots"))
///   std::printf("%s\n", png.c_str());
/// \endcode
std::vector<std::string>
writeAssessmentPlots(const Assessment& assessment,
                     const std::string& directory,
                     const PlotParameters& parameters = PlotParameters());

} // namespace crass
