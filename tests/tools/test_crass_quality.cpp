// Smoke test of crass-quality: one tiny synthetic body, the table's columns and sane
// values (no golden numbers: the figures depend on the fill under test).
#include "../support/grid_mesh.h"
#include "cli_fixture.h"
#include "crass_quality_cuts.h"
#include "crass_quality_oracle.h"
#include "crass_quality_places.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

using crass::test::Sandbox;

namespace {

std::vector<std::string>
cells(const std::string& row)
{
  std::vector<std::string> out;
  std::stringstream in(row);
  std::string cell;
  std::getline(in, cell, '|'); // before the first bar
  while (std::getline(in, cell, '|')) {
    const auto b = cell.find_first_not_of(' '), e = cell.find_last_not_of(' ');
    out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!out.empty() && out.back().empty())
    out.pop_back();
  return out;
}

double
percentOf(const std::string& cell)
{
  return std::stod(cell.substr(0, cell.find(' ')));
}

} // namespace

TEST_CASE("crass-quality --smoke writes the quality table", "[cli][quality]")
{
  Sandbox box;
  const auto r = crass::test::runCommand("cd '" + box.path("") +
                                         "' && '" CRASS_QUALITY_BINARY
                                         "' --smoke --points 20000 --cavities 4 --threads 2 -o q.md");
  INFO(r.output);
  REQUIRE(r.status == 0);
  std::ifstream in(box.path("q.md"));
  REQUIRE(in);
  // The cut table's row first, then the method table's (crass, Poisson).
  std::string line, header, row, method_header;
  std::vector<std::string> method_rows;
  while (std::getline(in, line)) {
    if (line.rfind("| scan | cavities", 0) == 0)
      header = line;
    else if (line.rfind("| scan | shape error against", 0) == 0)
      method_header = line;
    else if (line.rfind("| body-smoke", 0) == 0 && row.empty())
      row = line;
    else if (line.rfind("| body-smoke", 0) == 0)
      method_rows.push_back(line);
  }
  REQUIRE(!header.empty());
  REQUIRE(!row.empty());
  const std::vector<std::string> h = cells(header), v = cells(row);
  const std::vector<std::string> wanted{
      "cut",         "found as one closed loop", "filled",   "false fills", "coverage", "spill",
      "off-surface", "past open rims",           "fill time"};
  std::map<std::string, std::string> at;
  REQUIRE(v.size() == h.size());
  for (std::size_t k = 0; k < h.size(); ++k)
    at[h[k]] = v[k];
  for (const std::string& w : wanted) {
    INFO(w);
    CHECK(at.count(w));
  }
  const int cut = std::stoi(at["cut"]);
  CHECK(cut >= 3); // 4 asked, on a 20k body all fit
  CHECK(cut <= 4);
  CHECK(std::stoi(at["found as one closed loop"]) <= cut);
  CHECK(std::stoi(at["filled"]) <= cut);
  CHECK(std::stoi(at["false fills"]) >= 0);
  CHECK(std::stoi(at["gap fills"]) >= 0);
  for (const char* share : {"coverage", "spill", "off-surface"}) {
    INFO(share);
    CHECK(percentOf(at[share]) >= 0.0);
    CHECK(percentOf(at[share]) <= 100.0);
  }
  CHECK(at["past open rims"] == "- (closed)"); // the synthetic body is a closed surface
  CHECK(at["fill time"].find(" s") != std::string::npos);
  CHECK(std::stoul(at["points"]) == 20000);

  // The oracle (fresh samples of the same body at its sampling) covers nearly all.
  REQUIRE(at.count("oracle's coverage"));
  CHECK(percentOf(at["oracle's coverage"]) >= 90.0);
  CHECK(percentOf(at["oracle's coverage"]) <= 100.0);

  // crass, the oracle and the Poisson baseline side by side, on the same cuts.
  REQUIRE(!method_header.empty());
  REQUIRE(method_rows.size() == 3);
  const std::vector<std::string> mh = cells(method_header);
  for (std::size_t k = 0; k < method_rows.size(); ++k) {
    const std::vector<std::string> mv = cells(method_rows[k]);
    REQUIRE(mv.size() == mh.size());
    std::map<std::string, std::string> m;
    for (std::size_t j = 0; j < mh.size(); ++j)
      m[mh[j]] = mv[j];
    INFO(method_rows[k]);
    const char* method = k == 0 ? "crass" : k == 1 ? "oracle (fresh samples)" : "Poisson d10";
    CHECK(m["method"].rfind(method, 0) == 0);
    CHECK(percentOf(m["coverage"]) >= 0.0);
    CHECK(m["time"].find(" s") != std::string::npos);
    for (const char* key : {"shape error: per-cavity median", "mean", "median", "p95", "density"})
      CHECK(!m[key].empty());
  }
  // The baseline fills every cut cavity of this smooth body, and the oracle's points lie
  // on it (its shape error against the removed originals' planes is tiny).
  const std::vector<std::string> poisson = cells(method_rows[2]);
  CHECK(poisson[3] == std::to_string(cut) + " / " + std::to_string(cut));
  const std::vector<std::string> oracle = cells(method_rows[1]);
  CHECK(oracle[3] == std::to_string(cut) + " / " + std::to_string(cut));
  CHECK(std::stod(oracle[6]) < 0.1); // mean shape error, AMD
}

TEST_CASE("crass-quality --pictures refuses a missing viewer before any work", "[cli][quality]")
{
  Sandbox box;
  const auto r = crass::test::runCommand("cd '" + box.path("") +
                                         "' && '" CRASS_QUALITY_BINARY
                                         "' --smoke --points 20000 --cavities 2 -o q.md --pictures pics "
                                         "--viewer ./no-such-viewer");
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK(r.output.find("--pictures: no viewer at ./no-such-viewer") != std::string::npos);
  CHECK(!std::ifstream(box.path("q.md")));
}

#ifdef CRASS_VIEW_BINARY
TEST_CASE("crass-quality --pictures draws the hardest filled cavity and links it", "[cli][quality][viewer]")
{
  Sandbox box;
  const auto r = crass::test::runCommand("cd '" + box.path("") +
                                         "' && '" CRASS_QUALITY_BINARY
                                         "' --smoke --points 20000 --cavities 3 --poisson-depths none -o q.md "
                                         "--pictures pics --viewer '" CRASS_VIEW_BINARY "'");
  INFO(r.output);
  REQUIRE(r.status == 0);
  std::ifstream png(box.path("pics/body-smoke_hardest.png"), std::ios::binary);
  REQUIRE(png);
  const std::string bytes((std::istreambuf_iterator<char>(png)), {});
  CHECK(bytes.size() > 1000);
  CHECK(bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  std::ifstream in(box.path("q.md"));
  const std::string md((std::istreambuf_iterator<char>(in)), {});
  CHECK(md.find("## The hardest cavities") != std::string::npos);
  CHECK(md.find("](pics/body-smoke_hardest.png)") != std::string::npos);
  CHECK(md.find("shape error mean") != std::string::npos);
}
#endif

TEST_CASE("crass-quality --details tells per cut cavity which loops lie on its rim", "[cli][quality]")
{
  Sandbox box;
  const auto r = crass::test::runCommand(
      "cd '" + box.path("") +
      "' && '" CRASS_QUALITY_BINARY "' --smoke --points 20000 --cavities 4 --poisson-depths none --details -o q.md");
  INFO(r.output);
  REQUIRE(r.status == 0);
  // One match line per cut cavity; the found ones are the table's count.
  std::istringstream lines(r.output);
  std::string line;
  int matches = 0, found = 0;
  while (std::getline(lines, line))
    if (line.find(" match cavity ") != std::string::npos) {
      ++matches;
      found += line.find(", found") != std::string::npos ? 1 : 0;
      if (line.find(", found") != std::string::npos)
        CHECK(line.find("1 loops on its rim") != std::string::npos);
    }
  std::ifstream in(box.path("q.md"));
  std::string header, row;
  while (std::getline(in, line))
    if (line.rfind("| scan | cavities", 0) == 0)
      header = line;
    else if (line.rfind("| body-smoke", 0) == 0 && row.empty())
      row = line;
  const std::vector<std::string> h = cells(header), v = cells(row);
  REQUIRE(h.size() == v.size());
  std::map<std::string, std::string> at;
  for (std::size_t k = 0; k < h.size(); ++k)
    at[h[k]] = v[k];
  CHECK(matches == std::stoi(at["cut"]));
  CHECK(found == std::stoi(at["found as one closed loop"]));
}

TEST_CASE("crass-quality: loops on no cut rim are gap fills when their points stay on the surface", "[quality]")
{
  crass::quality::MatchResult match;
  match.unmatched_filled = {3, 5, 8};
  crass::quality::NewPointPlaces places;
  const auto add = [&](int loop, int count, int strays) {
    for (int k = 0; k < count; ++k)
      places.points.push_back({loop, k < strays});
  };
  add(1, 30, 30); // a cut cavity's loop: never counted here
  add(3, 20, 2);  // 10 % stray: a gap fill
  add(5, 10, 2);  // 20 %: a false fill
  // loop 8 added no point: it stays a false fill
  crass::quality::FillSplit split = crass::quality::splitFalseFills(match, places);
  CHECK(split.gap_fills == 1);
  CHECK(split.false_fills == 2);
  // Every point straying: all false fills.
  for (auto& p : places.points)
    p.stray = true;
  split = crass::quality::splitFalseFills(match, places);
  CHECK(split.gap_fills == 0);
  CHECK(split.false_fills == 3);
}

TEST_CASE("crass-quality: new points placed on the scan's mesh: its holes and faces are surface", "[quality]")
{
  // A 30 x 30 sheet at spacing 1 with a square hole (the vertices 10..18 dropped, so
  // its rim runs round 9..19), triangulated.
  const crass::test::GridMesh sheet = crass::test::gridWithHole(30, 10, 18);
  const pcl::PointCloud<pcl::PointNormal>& vertices = sheet.vertices;
  const std::vector<crass::MeshTriangle>& triangles = sheet.triangles;
  crass::SurfaceMesh mesh;
  mesh.vertices = &vertices;
  mesh.triangles = &triangles;

  // The cut (here: the sheet itself, unlabelled), then new points: loop 1 fills the
  // real hole, loop 2 lies on faces (0.2 above them), loop 3 floats 3 above, loop 4
  // lies in the sheet's plane 4 beyond its edge.
  pcl::PointCloud<pcl::PointNormal> filled = vertices;
  std::vector<int> labels(filled.size(), -1);
  const auto add = [&](int loop, const pcl::PointNormal& p) {
    filled.push_back(p);
    labels.push_back(loop);
  };
  for (double y = 11.5; y <= 17.5; y += 2.0)
    for (double x = 11.5; x <= 17.5; x += 2.0)
      add(1, crass::test::pointAt(x, y, 0.0));
  for (int k = 0; k < 3; ++k)
    add(2, crass::test::pointAt(3.5 + k, 3.5, 0.2));
  for (int k = 0; k < 3; ++k)
    add(3, crass::test::pointAt(4.5 + k, 24.5, 3.0));
  for (int k = 0; k < 4; ++k)
    add(4, crass::test::pointAt(33.0, 5.0 + 2 * k, 0.0));

  const crass::quality::NewPointPlaces places = crass::quality::placeNewPoints(filled, labels, {}, mesh, false, 1.0, 1);
  REQUIRE(places.points.size() == 16 + 3 + 3 + 4);
  for (const crass::quality::NewPointPlace& p : places.points) {
    INFO("loop " << p.loop);
    CHECK(p.stray == (p.loop >= 3));
  }
  CHECK(places.past_rim == 4);
  CHECK_FALSE(places.closed); // the sheet has open edges

  // Loops on no cut rim: the hole's and the faces' are gap fills, the others not.
  crass::quality::MatchResult match;
  match.unmatched_filled = {1, 2, 3, 4};
  const crass::quality::FillSplit split = crass::quality::splitFalseFills(match, places);
  CHECK(split.gap_fills == 2);
  CHECK(split.false_fills == 2);

  // Without a mesh the assessment decides; on a closed surface nothing is past a rim.
  std::vector<crass::NewPointError> assessed(places.points.size());
  for (std::size_t s = 0; s < assessed.size(); ++s) {
    assessed[s].off_surface = places.points[s].loop == 3;
    assessed[s].past_rim = places.points[s].loop == 4;
  }
  const crass::quality::NewPointPlaces open = crass::quality::placeNewPoints(filled, labels, assessed,
                                                                             crass::SurfaceMesh(), false, 1.0, 1);
  CHECK(open.past_rim == 4);
  CHECK(open.points[16 + 3].stray);
  const crass::quality::NewPointPlaces closed = crass::quality::placeNewPoints(filled, labels, assessed,
                                                                               crass::SurfaceMesh(), true, 1.0, 1);
  CHECK(closed.closed);
  CHECK(closed.past_rim == 0);
  CHECK_FALSE(closed.points.back().stray);
  // One assessed entry per new point, or a clear error.
  assessed.pop_back();
  CHECK_THROWS_AS(crass::quality::placeNewPoints(filled, labels, assessed, crass::SurfaceMesh(), false, 1.0, 1),
                  std::logic_error);
}

namespace {

/// Two square sheets of 40 x 40 points at spacing 1, the upper at z = `gap` facing up,
/// the lower at z = 0 facing down (a plate of thickness `gap` seen from both sides).
pcl::PointCloud<pcl::PointNormal>
plate(double gap)
{
  pcl::PointCloud<pcl::PointNormal> cloud;
  for (int side = 0; side < 2; ++side)
    for (int i = 0; i < 40; ++i)
      for (int j = 0; j < 40; ++j) {
        pcl::PointNormal p;
        p.x = float(i);
        p.y = float(j);
        p.z = side == 0 ? float(gap) : 0.0f;
        p.normal_x = p.normal_y = 0.0f;
        p.normal_z = side == 0 ? 1.0f : -1.0f;
        cloud.push_back(p);
      }
  return cloud;
}

/// A disc of radius 6 cut out of the upper sheet of `cloud`, centred at (20, 20, z).
crass::ArtificialCut
cutUpperDisc(const pcl::PointCloud<pcl::PointNormal>& cloud, double z)
{
  crass::ArtificialCavity c;
  c.id = 0;
  c.centre = Eigen::Vector3d(20.0, 20.0, z);
  c.normal = Eigen::Vector3d::UnitZ();
  c.radius = c.radius2 = 6.0;
  crass::CavityCutParameters parameters;
  parameters.link_distance = 1.5;
  return crass::cutArtificialCavities(cloud, {c}, parameters);
}

} // namespace

TEST_CASE("crass-quality: cuts across a part thinner than 2 AMD are told apart", "[quality]")
{
  // AMD 1: a plate 1 thick has its far side within 2 AMD of every removed point; one
  // 5 thick, and a single sheet, have none.
  const crass::ArtificialCut thin = cutUpperDisc(plate(1.0), 1.0);
  REQUIRE(thin.cavities.size() == 1);
  REQUIRE(thin.cavities[0].points > 50);
  // Only the upper sheet is cut: the lower one faces away from the cavity.
  for (const pcl::PointNormal& p : thin.removed)
    REQUIRE(p.z == 1.0f);
  CHECK(crass::quality::thinPartCavities(thin, 1.0) == std::vector<int>{0});

  const crass::ArtificialCut thick = cutUpperDisc(plate(5.0), 5.0);
  REQUIRE(thick.cavities.size() == 1);
  REQUIRE(thick.cavities[0].points > 50);
  CHECK(crass::quality::thinPartCavities(thick, 1.0).empty());
  // The same thick plate is thin at a coarser spacing (AMD 3: the far side within 6).
  CHECK(crass::quality::thinPartCavities(thick, 3.0) == std::vector<int>{0});

  pcl::PointCloud<pcl::PointNormal> sheet = plate(1.0);
  sheet.resize(1600); // the upper sheet only
  const crass::ArtificialCut single = cutUpperDisc(sheet, 1.0);
  REQUIRE(single.cavities[0].points > 50);
  CHECK(crass::quality::thinPartCavities(single, 1.0).empty());
}

TEST_CASE("crass-quality: cavities near an open rim are dropped and the rest renumbered", "[quality]")
{
  std::vector<crass::ArtificialCavity> cavities(3);
  for (int k = 0; k < 3; ++k) {
    cavities[std::size_t(k)].id = 10 + k;
    cavities[std::size_t(k)].centre = Eigen::Vector3d(30.0 * k, 0.0, 0.0);
    cavities[std::size_t(k)].radius = cavities[std::size_t(k)].radius2 = 5.0;
  }
  // A rim point 8 from the middle cavity's centre: within its reach + 4 AMD (9).
  crass::quality::keepAwayFrom({Eigen::Vector3d(30.0, 8.0, 0.0)}, 1.0, cavities);
  REQUIRE(cavities.size() == 2);
  CHECK(cavities[0].centre.x() == 0.0);
  CHECK(cavities[1].centre.x() == 60.0);
  CHECK(cavities[0].id == 0);
  CHECK(cavities[1].id == 1);
}

TEST_CASE("crass-quality: the faces of a sharp valley are no thin part", "[quality]")
{
  // Two sheets rising at 60 degrees from a valley along y = 0 (their normals 120
  // degrees apart): a disc cut on one face next to the valley has kept points of the
  // other face within 2 AMD whose normals face away from its own, in front of it, not
  // behind, so it is no thin part.
  const double t = 60.0 * EIGEN_PI / 180.0;
  pcl::PointCloud<pcl::PointNormal> valley;
  for (int side : {-1, 1})
    for (int i = 1; i <= 40; ++i)
      for (int j = 0; j < 40; ++j) {
        const double run = 0.5 * (i - 0.5); // up the face
        pcl::PointNormal p;
        p.x = float(j);
        p.y = float(side * run * std::cos(t));
        p.z = float(run * std::sin(t));
        p.getNormalVector3fMap() = Eigen::Vector3f(0.0f, float(-side * std::sin(t)), float(std::cos(t)));
        valley.push_back(p);
      }
  crass::ArtificialCavity c;
  c.id = 0;
  c.centre = Eigen::Vector3d(20.0, 2.5 * std::cos(t), 2.5 * std::sin(t));
  c.normal = Eigen::Vector3d(0.0, -std::sin(t), std::cos(t));
  c.axis = Eigen::Vector3d::UnitX();
  c.radius = c.radius2 = 3.0;
  crass::CavityCutParameters parameters;
  parameters.link_distance = 1.5;
  const crass::ArtificialCut cut = crass::cutArtificialCavities(valley, {c}, parameters);
  REQUIRE(cut.cavities[0].points > 20);
  for (const pcl::PointNormal& r : cut.removed)
    REQUIRE(r.y > 0.0f); // one face only
  // Enough of the removed points see the other face within 2, facing away, for the
  // rule to fire if it asked no more.
  std::size_t facing_away = 0;
  for (const pcl::PointNormal& r : cut.removed)
    for (const pcl::PointNormal& k : cut.kept)
      if ((k.getVector3fMap() - r.getVector3fMap()).norm() < 2.0f &&
          k.getNormalVector3fMap().dot(r.getNormalVector3fMap()) < 0.0f) {
        ++facing_away;
        break;
      }
  REQUIRE(4 * facing_away > cut.removed.size());
  CHECK(crass::quality::thinPartCavities(cut, 1.0).empty());
}

namespace {

/// Points on a lattice of spacing 0.5 over [0, 40] x [0, 20] of the height field
/// z = -2 exp(-|p - dent|^2 / 32) + 2 exp(-|p - bump|^2 / 32), with its normals (+z side).
pcl::PointCloud<pcl::PointNormal>
dentAndBump(const Eigen::Vector2d& dent, const Eigen::Vector2d& bump)
{
  pcl::PointCloud<pcl::PointNormal> cloud;
  for (int i = 0; i <= 80; ++i)
    for (int j = 0; j <= 40; ++j) {
      const Eigen::Vector2d xy(0.5 * i, 0.5 * j);
      double z = 0.0;
      Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
      for (const auto& [centre, height] : {std::pair{dent, -2.0}, std::pair{bump, 2.0}}) {
        const Eigen::Vector2d d = xy - centre;
        const double g = height * std::exp(-d.squaredNorm() / 32.0);
        z += g;
        gradient += -g * d / 16.0;
      }
      pcl::PointNormal p;
      p.getVector3fMap() = Eigen::Vector3f(float(xy.x()), float(xy.y()), float(z));
      p.getNormalVector3fMap() = Eigen::Vector3d(-gradient.x(), -gradient.y(), 1.0).normalized().cast<float>();
      cloud.push_back(p);
    }
  return cloud;
}

} // namespace

TEST_CASE("crass-quality: concave places are found in dents, not on bumps", "[quality]")
{
  const Eigen::Vector2d dent(10.0, 10.0), bump(30.0, 10.0);
  const pcl::PointCloud<pcl::PointNormal> cloud = dentAndBump(dent, bump);
  const std::vector<Eigen::Vector3d> places = crass::quality::concavePlaces(cloud, 4.0, 2, 5);
  REQUIRE(!places.empty());
  // The most concave place is the dent's bottom; none lies on the bump.
  CHECK((places.front().head<2>() - dent).norm() < 1.5);
  for (const Eigen::Vector3d& p : places)
    CHECK((p.head<2>() - bump).norm() > 4.0);
  // At most 4 x count, at least the radius apart.
  CHECK(places.size() <= 8);
  for (std::size_t a = 0; a < places.size(); ++a)
    for (std::size_t b = a + 1; b < places.size(); ++b)
      CHECK((places[a] - places[b]).norm() >= 4.0);
  // A flat sheet has no concave place.
  pcl::PointCloud<pcl::PointNormal> flat = cloud;
  for (pcl::PointNormal& p : flat) {
    p.z = 0.0f;
    p.getNormalVector3fMap() = Eigen::Vector3f::UnitZ();
  }
  CHECK(crass::quality::concavePlaces(flat, 4.0, 2, 5).empty());
}

TEST_CASE("crass-quality: placed cavities keep their gap and stop at the limit", "[quality]")
{
  const pcl::PointCloud<pcl::PointNormal> cloud = dentAndBump({10.0, 10.0}, {30.0, 10.0});
  const std::vector<Eigen::Vector3d> places = {
      {5.0, 5.0, 0.0}, {6.0, 5.0, 0.0}, {20.0, 10.0, 0.0}, {35.0, 10.0, 0.0}, {35.0, 5.0, 0.0}};
  std::vector<crass::ArtificialCavity> all;
  crass::quality::addPlacedCavities(cloud, places, 2.0, 3.0, 1, all);
  // The second and the fifth lie too close to one before them.
  REQUIRE(all.size() == 3);
  for (std::size_t k = 0; k < all.size(); ++k)
    CHECK(all[k].id == int(k));
  std::vector<crass::ArtificialCavity> limited;
  crass::quality::addPlacedCavities(cloud, places, 2.0, 3.0, 1, limited, 2);
  REQUIRE(limited.size() == 2);
  CHECK(limited[0].centre.isApprox(all[0].centre));
  CHECK(limited[1].centre.isApprox(all[1].centre));
}

TEST_CASE("crass-quality: a mesh sampled whole, with smooth normals", "[quality]")
{
  // The 21 x 21 grid sheet (area 400), its vertex normals tilting with x.
  crass::test::GridMesh mesh = crass::test::gridWithHole(21, 21, 21);
  const auto tilt = [](double x) { return Eigen::Vector3d(0.02 * (x - 10.0), 0.0, 1.0).normalized(); };
  for (pcl::PointNormal& v : mesh.vertices)
    v.getNormalVector3fMap() = tilt(v.x).cast<float>();
  const pcl::PointCloud<pcl::PointNormal> cloud = crass::quality::sampleMesh(mesh.vertices, mesh.triangles, 2000, 3);
  CHECK(cloud.size() > 1800);
  CHECK(cloud.size() < 2200);
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < cloud.size(); a += 7)
    for (std::size_t b = 0; b < cloud.size(); ++b)
      if (b != a)
        nearest = std::min(nearest, double((cloud[a].getVector3fMap() - cloud[b].getVector3fMap()).norm()));
  // Poisson-disk: no two points closer than a fair share of sqrt(area / count) = 0.45.
  CHECK(nearest > 0.2);
  double worst = 0.0;
  for (const pcl::PointNormal& p : cloud) {
    REQUIRE(p.z == 0.0f);
    REQUIRE(p.x >= 0.0f);
    REQUIRE(p.x <= 20.0f);
    // The vertex normals interpolated: linear in x along each face, as the tilt is.
    worst = std::max(worst, std::acos(std::min(1.0, p.getNormalVector3fMap().cast<double>().dot(tilt(p.x)))));
  }
  CHECK(worst < 0.2 * EIGEN_PI / 180.0);
  // Near the cavities only, with face normals: every normal is the sheet's.
  crass::ArtificialCavity c;
  c.centre = Eigen::Vector3d(10.0, 10.0, 0.0);
  c.radius = c.radius2 = 2.0;
  const pcl::PointCloud<pcl::PointNormal> near = crass::quality::sampleMeshNear(mesh.vertices, mesh.triangles, {c}, 0.5,
                                                                                1.0, 3);
  REQUIRE(!near.empty());
  for (const pcl::PointNormal& p : near) {
    REQUIRE(std::abs(p.getNormalVector3fMap().z()) == Approx(1.0f));
    REQUIRE((Eigen::Vector2d(p.x, p.y) - c.centre.head<2>()).norm() < 2.0 + 1.0 + 1.5);
  }
}

TEST_CASE("crass-quality: the cut's links reach across scan lines", "[quality]")
{
  // A square lattice of spacing 1 (AMD 1): the 8th neighbour at sqrt 2, the link stays
  // 2.5 AMD. Lines 2.5 apart with points 1 apart along them (AMD 1): the 8th neighbour
  // lies on the next line, and the link reaches past it.
  pcl::PointCloud<pcl::PointNormal> lattice, lines;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j) {
      pcl::PointNormal p;
      p.getVector3fMap() = Eigen::Vector3f(float(i), float(j), 0.0f);
      p.getNormalVector3fMap() = Eigen::Vector3f::UnitZ();
      lattice.push_back(p);
      p.y = 2.5f * float(j);
      lines.push_back(p);
    }
  CHECK(crass::quality::cutLinkDistance(lattice, 1.0) == Approx(2.5));
  const double link = crass::quality::cutLinkDistance(lines, 1.0);
  CHECK(link > 3.0);
  CHECK(link < 4.0);
  // A disc cut over those links takes stretches of several lines, not of one.
  crass::ArtificialCavity c;
  c.id = 0;
  c.centre = Eigen::Vector3d(30.0, 75.0, 0.0);
  c.normal = Eigen::Vector3d::UnitZ();
  c.axis = Eigen::Vector3d::UnitX();
  c.radius = c.radius2 = 6.0;
  crass::CavityCutParameters parameters;
  parameters.link_distance = link;
  const crass::ArtificialCut cut = crass::cutArtificialCavities(lines, {c}, parameters);
  std::set<float> cut_lines;
  for (const pcl::PointNormal& p : cut.removed)
    cut_lines.insert(p.y);
  CHECK(cut_lines.size() >= 4);
  parameters.link_distance = 2.4;
  CHECK(crass::cutArtificialCavities(lines, {c}, parameters).removed.size() < cut.removed.size() / 3);
}
