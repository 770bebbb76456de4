// Which cavities get labels, and what the labels and the cavity info say, on a report
// with hundreds of loops (a real scan's) and on one without kinds (an older crass).

#include "../support/temp_dir.h"

#include <crass/viewer/cavity_labels.h>
#include <crass/viewer/run_report.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <set>

namespace {

const char* const kKinds[] = {"outer_rim", "opening", "sampling_gap", "open_fragment"};

/// A report of `count` cavities: every 25th is a filled hole, the others skipped
/// (open, too_large or covered) with a kind each; `with_kinds` false leaves `kind` out
/// as reports did before crass classified loops.
std::string
manyCavitiesReport(int count, bool with_kinds)
{
  static const char* const statuses[] = {"open", "too_large", "covered"};
  std::string json = "{\"amd\": {\"value\": 2.0}, \"cavities\": [\n";
  for (int id = 0; id < count; ++id) {
    const bool filled = id % 25 == 0;
    json += std::string(id ? ",\n" : "") + "{\"id\": " + std::to_string(id) + ", \"status\": \"" +
            (filled ? "filled" : statuses[id % 3]) + "\"";
    if (with_kinds)
      json += std::string(", \"kind\": \"") + (filled ? "hole" : kKinds[id % 4]) + "\"";
    json += ", \"boundary_points\": " + std::to_string(10 + id) +
            ", \"closed\": true, \"diameter\": 8.0, \"points_added\": " + std::to_string(filled ? 40 : 0) + "}";
  }
  return json + "\n]}\n";
}

crass::ViewerData
viewerDataOf(const crass::RunReport& report)
{
  crass::ViewerData data;
  data.amd = report.amd;
  data.has_status = true;
  for (const crass::ReportedCavity& c : report.cavities) {
    crass::ViewerCavity v;
    v.report = c;
    v.kind = c.kind;
    data.cavities.push_back(v);
  }
  return data;
}

} // namespace

TEST_CASE("labels: filled and selected cavities only by default, all on demand", "[cavity_labels]")
{
  crass::test::TempDir dir;
  const int count = 400;
  std::ofstream(dir.file("many.json")) << manyCavitiesReport(count, true);
  const crass::RunReport report = crass::loadRunReport(dir.file("many.json"));
  REQUIRE(report.cavities.size() == std::size_t(count));
  // The kinds are read as written.
  CHECK(report.cavities[0].kind == "hole");
  CHECK(report.cavities[1].kind == "opening");
  CHECK(report.cavities[3].kind == "open_fragment");
  CHECK(report.cavities[3].status == crass::CavityStatus::Open);

  const crass::ViewerData data = viewerDataOf(report);
  std::vector<int> filled;
  for (int id = 0; id < count; id += 25)
    filled.push_back(id);

  // Filled only: 16 labels out of 400, not label soup.
  CHECK(crass::labelledCavities(data, crass::LabelMode::Filled, {}) == filled);
  // The selected cavities (framed, picked) get theirs too, even when skipped.
  std::vector<int> with_selected = filled;
  with_selected.insert(std::upper_bound(with_selected.begin(), with_selected.end(), 7), 7);
  with_selected.insert(std::upper_bound(with_selected.begin(), with_selected.end(), 333), 333);
  CHECK(crass::labelledCavities(data, crass::LabelMode::Filled, {333, 7}) == with_selected);
  // A selected cavity that is filled anyway is not labelled twice; an unknown id
  // labels nothing.
  CHECK(crass::labelledCavities(data, crass::LabelMode::Filled, {25, 9999}) == filled);
  // All, on demand; none.
  const std::vector<int> all = crass::labelledCavities(data, crass::LabelMode::All, {});
  REQUIRE(all.size() == std::size_t(count));
  CHECK(std::set<int>(all.begin(), all.end()).size() == std::size_t(count));
  CHECK(crass::labelledCavities(data, crass::LabelMode::None, {333}).empty());

  // Without statuses (maps without a report) every cavity counts as filled.
  crass::ViewerData unknown = data;
  unknown.has_status = false;
  CHECK(crass::labelledCavities(unknown, crass::LabelMode::Filled, {}).size() == std::size_t(count));
}

TEST_CASE("labels and cavity info show the kind where the report has one", "[cavity_labels]")
{
  crass::test::TempDir dir;
  std::ofstream(dir.file("kinds.json")) << manyCavitiesReport(30, true);
  std::ofstream(dir.file("old.json")) << manyCavitiesReport(30, false);
  const crass::ViewerData data = viewerDataOf(crass::loadRunReport(dir.file("kinds.json")));
  const crass::ViewerData old = viewerDataOf(crass::loadRunReport(dir.file("old.json")));

  // A filled hole: its id alone. A skipped loop: id, reason, kind.
  CHECK(crass::cavityLabel(data.cavities[0], true) == "0");
  CHECK(crass::cavityLabel(data.cavities[1], true) == "1 too_large, opening");
  CHECK(crass::cavityLabel(data.cavities[4], true) == "4 too_large, outer_rim");
  CHECK(crass::cavityLabel(old.cavities[4], true) == "4 too_large");
  CHECK(old.cavities[4].kind.empty());
  // A filled loop that is not a hole says what it is.
  crass::ViewerCavity gap = data.cavities[0];
  gap.kind = "sampling_gap";
  CHECK(crass::cavityLabel(gap, true) == "0 sampling_gap");

  CHECK(crass::cavityStatusText(data.cavities[0], true) == "filled, hole");
  CHECK(crass::cavityStatusText(data.cavities[2], true) == "covered, sampling_gap");
  CHECK(crass::cavityStatusText(old.cavities[2], true) == "covered");
  CHECK(crass::cavityStatusText(data.cavities[2], false) == "sampling_gap");
  CHECK(crass::cavityStatusText(old.cavities[2], false).empty());

  const std::string info = crass::describeCavity(data.cavities[25], data);
  INFO(info);
  CHECK(info.find("cavity 25: filled, hole, 35 boundary points, diameter 8 (4.0 "
                  "amd)") == 0);
  CHECK(info.find("40 points added") != std::string::npos);
  const std::string old_info = crass::describeCavity(old.cavities[5], old);
  INFO(old_info);
  CHECK(old_info.find("cavity 5: covered, 15 boundary points") == 0);
}
