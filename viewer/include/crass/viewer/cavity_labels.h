#pragma once

#include <crass/viewer/layers.h>
#include <crass/viewer/viewer_data.h>

#include <string>
#include <vector>

namespace crass {

/// Whether cavity `c` gets its id label in `mode`: Filled labels the filled cavities
/// (every cavity when `has_status` is false, their status being unknown) and those
/// whose id is in `selected`; All labels every cavity; None none. Whether the label
/// shows also depends on its layer (cavities or skipped), which the scene checks.
bool
isLabelled(const ViewerCavity& c, bool has_status, LabelMode mode, const std::vector<int>& selected);

/// The ids of the cavities of `data` labelled in `mode`, in the order of
/// `data.cavities` (increasing id).
///
/// \code
/// // The cavity the camera frames is labelled even when the gate skipped it.
/// const std::vector<int> ids =
///     crass::labelledCavities(data, crass::LabelMode::Filled, {7});
/// \endcode
std::vector<int>
labelledCavities(const ViewerData& data, LabelMode mode, const std::vector<int>& selected);

/// Status and kind as picking and the status line print them: "filled, hole",
/// "open, outer_rim", "skipped: DETAIL", "hole" (status unknown), "" (neither known).
std::string
cavityStatusText(const ViewerCavity& c, bool has_status);

/// The text of a cavity's label: its id, and for a skipped cavity its status and kind
/// ("12 open, outer_rim"); a filled one shows its kind only when it is not "hole"
/// ("5 sampling_gap"), so that the usual case stays a bare number.
std::string
cavityLabel(const ViewerCavity& c, bool has_status);

/// One line about a cavity for the status line: id, status and kind, boundary
/// points, diameter (cloud units and AMD), points added.
std::string
describeCavity(const ViewerCavity& c, const ViewerData& data);

} // namespace crass
