#pragma once

// The cavity list that `crass cut` writes next to the cut and `crass assess` reads:
// one JSON file describing the artificial cavities.

#include <crass/assess/artificial_cavities.h>

#include <string>
#include <vector>

namespace crass {

/// The cavity list as JSON text: {"source", "amd", "cavities": [{id, shape, centre,
/// normal, axis, radii, harmonics and phases (blobs only), points}]}, with a final
/// newline.
std::string
cavityListJson(const std::vector<ArtificialCavity>& cavities, const std::string& source, double amd);

/// Writes cavityListJson(...) to `path` atomically. Throws IoError naming the file.
void
writeCavityList(const std::string& path,
                const std::vector<ArtificialCavity>& cavities,
                const std::string& source,
                double amd);

/// Reads a cavity list: any JSON with a "cavities" array of such objects (`id`,
/// `centre` and `normal` required; `shape` defaults to disc, `axis` to a vector
/// orthogonal to the normal; `radii`, `harmonics`, `phases` and `points` optional).
/// Throws IoError with one line naming the file for a missing file, bad JSON or a bad
/// cavity.
std::vector<ArtificialCavity>
readCavityList(const std::string& path);

} // namespace crass
