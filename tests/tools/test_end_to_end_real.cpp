// End-to-end quality tests of issue 9 on the real scans of ../shared/data (skipped
// with a warning when the folder is absent): seeded cavities cut, `crass fill` with
// the built-in defaults (normals estimated where the file has none), `crass assess
// --json`; and the real holes of the two Stanford bunny files against their own mesh
// or range grid (`crass assess --mesh`).
//
// Bounds are measured values with a margin (seeds 1-3 measured, CRASS_E2E_VERBOSE=1
// prints them; each test runs one seed). Where the code misses a target of issue 9
// today the bound is what it does now and the comment says so: these are regression
// bounds there, not the targets.
#include "end_to_end.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>

using crass::test::FillMeasures;
using crass::test::Sandbox;

namespace {

/// The path of the scan `name` in the shared data folder, or "" (with a warning) when
/// it is absent.
std::string
realScan(const std::string& name)
{
  const std::string dir = crass::test::sharedDataDir();
  if (dir.empty()) {
    WARN("shared data folder not found (set CRASS_SHARED_DATA to point at it): skipping " << name);
    return "";
  }
  const std::string path = dir + "/" + name;
  if (!std::filesystem::exists(path)) {
    WARN(path << " is missing: skipped");
    return "";
  }
  return path;
}

struct CutBounds {
  double coverage;     // at least
  double spill;        // at most
  double off_surface;  // at most, of the new points within 2 AMD of a removed original
  int past_rim;        // at most
  std::size_t filled;  // cut cavities filled, at least
  std::size_t cut = 5; // cavities of 12 points or more, at least (5 are asked for)
};

/// Bounds on the fill of the uncut scan against its own mesh (`crass assess --mesh`).
struct MeshBounds {
  double added_share;   // new points over the scan's points, at most
  int past_rim;         // at most
  int false_fill;       // new points in no hole, at most
  int holes_filled;     // at least
  double hole_coverage; // every hole's coverage, at least (when holes_filled > 0)
};

/// Gives the scan normals as `crass fill` would (the file's, or estimated by the
/// default normals stage), cuts 5 cavities of 4-10 AMD over 2.5 AMD links, writes the
/// cut without normals when the file had none, fills and assesses.
FillMeasures
runCut(const Sandbox& box, const std::string& path, const std::string& label, int seed)
{
  seed = crass::test::seedFor(seed);
  box.write("normals.yaml", "pipeline:\n  - stage: normals\n");
  auto r = box.crass("fill '" + path + "' -o scan.ply -c normals.yaml --quiet");
  {
    INFO(r.output);
    REQUIRE(r.status == 0);
  }
  const bool file_normals = YAML::LoadFile(box.path("scan_report.json"))["input"]["normals"].as<std::string>() ==
                            "file";
  crass::test::cutRandom(box, "scan.ply", 5, "4amd:10amd", seed);
  // As crass-quality does: irregular meshes break crass cut's 1.5 AMD neighbour graph.
  const auto [crass_cut, sheet_cut] = crass::test::recutOnSheet(box, "scan.ply", 2.5);
  if (double(crass_cut) < 0.8 * double(sheet_cut))
    WARN("known: crass cut removed " << crass_cut << " points where the cut over 2.5 AMD links removes " << sheet_cut
                                     << "; the test uses the latter");
  std::string input = "cut.ply";
  if (!file_normals) {
    crass::test::stripNormals(box, "cut.ply", "cut_no_normals.ply");
    input = "cut_no_normals.ply";
  }
  return crass::test::fillAndAssess(box, input, label + " seed " + std::to_string(seed), true);
}

void
checkCut(const FillMeasures& m, const CutBounds& b)
{
  INFO(m.summary);
  CHECK(m.cut >= b.cut);
  CHECK(m.cut_filled >= b.filled);
  CHECK(m.coverage >= b.coverage);
  CHECK(m.spill <= b.spill);
  CHECK(m.off_surface_near_cut <= b.off_surface);
  CHECK(m.past_rim <= b.past_rim);
}

/// Fills the uncut scan with the defaults and measures it against its own mesh.
void
checkMesh(const Sandbox& box, const std::string& path, const MeshBounds& b)
{
  auto r = box.crass("fill '" + path + "' -o uncut_filled.ply --quiet" + crass::test::extraFillArgs());
  {
    INFO(r.output);
    REQUIRE(r.status == 0);
  }
  r = box.crass("assess --mesh '" + path + "' --filled uncut_filled.ply --json mesh.json --quiet");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const YAML::Node m = YAML::LoadFile(box.path("mesh.json"));
  std::ostringstream s;
  s << path << " uncut against its mesh: " << m["new_points"].as<int>() << " new points ("
    << 100.0 * m["added_share"].as<double>() << " %), holes " << m["holes_filled"].as<int>() << " / "
    << m["holes"].as<int>() << " filled, false fill " << m["false_fill"].as<int>() << ", past rims "
    << m["past_rim"].as<int>() << "; hole coverage";
  double least = 1.0;
  for (const YAML::Node& loop : m["loops"])
    if (loop["kind"].as<std::string>() == "hole") {
      s << " " << loop["coverage"].as<double>();
      least = std::min(least, loop["coverage"].as<double>());
    }
  if (crass::test::verbose())
    std::printf("%s\n", s.str().c_str());
  INFO(s.str());
  CHECK(m["added_share"].as<double>() <= b.added_share);
  CHECK(m["past_rim"].as<int>() <= b.past_rim);
  CHECK(m["false_fill"].as<int>() <= b.false_fill);
  CHECK(m["holes_filled"].as<int>() >= b.holes_filled);
  if (b.holes_filled > 0)
    CHECK(least >= b.hole_coverage);
}

void
scanTest(const std::string& file, int seed, const CutBounds& cut, const MeshBounds* mesh)
{
  const std::string path = realScan(file);
  if (path.empty())
    return;
  Sandbox box;
  checkCut(runCut(box, path, file, seed), cut);
  if (mesh)
    checkMesh(box, path, *mesh);
}

} // namespace

// Measured as coverage / spill / off-surface near the cut / past rims / cut cavities
// filled (of those that removed 12 points or more),
// and the uncut scan against its mesh as points added / false fill / past rims.

// Seeds 1-3: 1 / 0.045 / 0 / 6 / 5 of 5, 0.927 / 0.061 / 0.025 / 6 / 5, 0.813 / 0.075 /
// 0.10 / 6 / 5. Uncut: 60
// points (0.045 %), all false fill, 4 past rims. Misses the targets: one loop on the
// intact statue is filled on every seed (6 points past rims in the cut, 4 in the uncut
// scan), and seed 3 has 10 % of the new points off the surface (a fold).
TEST_CASE("end to end on a real scan: igea", "[cli][e2e][shared_data]")
{
  const MeshBounds mesh{0.002, 8, 120, 0, 0.0};
  scanTest("igea.ply", 1, {0.95, 0.08, 0.01, 10, 5}, &mesh);
}

// Seeds 1-3: 1 / 0.575 / 0 / 491 / 5 of 5, 0.719 / 0.632 / 0 / 498 / 4, 0.758 / 0.542 /
// 0.085 / 505 / 5 (the spill is the base, below).
// Uncut: 1380 points (3.9 %) in the bust's flat base, which the mesh closes with
// triangles up to 12 AMD long (a sampling gap, which issue 9 lets be filled on the
// surface); `crass assess` counts 506 of them past a rim since it measures against
// the vertices, not the faces. Whether that fill is on the base plane is not measured
// here. Bounds: what it does now, with a margin.
TEST_CASE("end to end on a real scan: nefertiti_lowres", "[cli][e2e][shared_data]")
{
  const MeshBounds mesh{0.05, 600, 1700, 0, 0.0};
  scanTest("nefertiti_lowres.obj", 1, {0.95, 0.65, 0.01, 600, 5}, &mesh);
}

// Seeds 1-3: 0.489 / 0.472 / 0.108 / 108 / 3 of 5, 0.697 / 0.401 / 0.093 / 60 / 4,
// 0.393 / 0.587 / 0 / 104 / 3.
// Uncut: 683 points (1.4 %), all false fill, 108 past the open rim at the neck. Misses
// the targets (cavities not filled, off-surface, points past the open rim); bounds:
// what it does now, with a margin. Since the max_fit_residual gate (1.5 AMD), seed 1
// fills 2 of 5: cavity 1's patch (RMS 1.5-3 AMD) covered 35 % of it and took the
// off-surface share near the cut from 0.032 to 0.137, so it is refused now: coverage
// 0.40, off-surface 0.032 (measured), hence the bounds 0.38 and 2 (was 0.42 and 3).
TEST_CASE("end to end on a real scan: flame_head_scan", "[cli][e2e][shared_data]")
{
  const MeshBounds mesh{0.02, 140, 850, 0, 0.0};
  scanTest("flame_head_scan.obj", 1, {0.38, 0.55, 0.15, 140, 2}, &mesh);
}

// Normals from the file. Band fit, seeds 1-3: 0 of 2, 0 of 3, 1 of 3 filled (coverage
// 0.02 overall, 0.95 of the one filled; spill 0.024, off-surface 0). Its 10k vertices
// are dense at the head and hands, so the AMD is small there and the cut cavities
// elsewhere are 15-40 cm wide, across a limb or the torso's flank: their rims turn
// more than max_rim_tilt and wrap round no single cylinder, so they are refused
// (not_height_field) rather than filled off the body. Seed 3 runs. Uncut: nothing
// added, its one hole not filled. Misses the coverage targets badly; bounds: what it
// does now, with a margin, and no point off the surface.
TEST_CASE("end to end on a real scan: smplx_neutral_body", "[cli][e2e][shared_data]")
{
  const MeshBounds mesh{0.005, 0, 50, 0, 0.0};
  CutBounds cut{0.01, 0.1, 0.02, 0, 1};
  cut.cut = 3;
  scanTest("smplx_neutral_body.obj", 3, cut, &mesh);
}

// No faces (no mesh check). Seeds 1-3: 0.267 / 0.647 / 0.032 / 55 / 1 of 4, 0 / 1 / 0 /
// 32 / 0 of 4, 0.237 / 0.586 / 0 / 40 / 1 of 5, with 3-4 false fills. Misses the targets; bounds: what
// it does now, with a margin.
TEST_CASE("end to end on a real scan: bps_fullbody_scan_10k", "[cli][e2e][shared_data]")
{
  CutBounds cut{0.2, 0.72, 0.06, 80, 1};
  cut.cut = 4;
  scanTest("bps_fullbody_scan_10k.ply", 1, cut, nullptr);
}

// Seeds 1-3: 0.939 / 0.466 / 0.020 / - / 5 of 5, 0.853 / 0.525 / 0.057 / - / 5, 0.838 /
// 0.44 / 0.077 / - / 4. The cut's spill and past-rim count hold the fills of the 5
// real base holes (440 points past rims), so the latter is not bounded; the mesh
// check is. Uncut: 5 of 5 base holes filled, covered
// 99.8, 100, 99.9, 100, 94.5 % (target 90 %), 1096 points (3.0 %), 35 in no hole, 0
// past rims. Misses the off-surface target near the cut (2-8 %).
TEST_CASE("end to end on a real scan: stanford_bunny_zipper", "[cli][e2e][shared_data]")
{
  const MeshBounds mesh{0.035, 0, 60, 5, 0.9};
  scanTest("stanford_bunny_zipper.ply", 1, {0.9, 0.5, 0.04, 100000, 5}, &mesh);
}

// Seeds 1-3: 0.483 / 0.174 / 0.024 / 28 / 3 of 5, 0.625 / 0.136 / 0 / 28 / 4, 0.852 /
// 0.105 / 0.013 / 28 / 4.
// The cut's 28 points past rims are one of the view's own holes filled (on every
// seed; the mesh check counts it as a hole, 0 past rims). Uncut: 103 points (0.26 %;
// target at most 2 %), 2 of its 41 holes filled, 5 in no hole, 0 past the rim.
// Misses the targets: cut cavities not filled, off-surface above 1 %.
TEST_CASE("end to end on a real scan: stanford_bunny_rangescan_bun000", "[cli][e2e][shared_data]")
{
  const MeshBounds mesh{0.02, 0, 20, 0, 0.0};
  scanTest("stanford_bunny_rangescan_bun000.ply", 1, {0.42, 0.21, 0.05, 40, 3}, &mesh);
}
