// Smoke test of crass-quality: one tiny synthetic body, the table's columns and sane
// values (no golden numbers: the figures depend on the fill under test).
#include "cli_fixture.h"
#include "crass_quality_match.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <map>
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

TEST_CASE("crass-quality: loops on no cut rim are gap fills when their points stay on the surface", "[quality]")
{
  crass::quality::MatchResult r;
  r.unmatched_filled = {3, 5, 8};
  r.false_fills = 3;
  std::vector<int> label;
  std::vector<bool> stray;
  const auto add = [&](int id, int count, int strays) {
    for (int k = 0; k < count; ++k) {
      label.push_back(id);
      stray.push_back(k < strays);
    }
  };
  add(1, 30, 30); // a cut cavity's loop: never counted here
  add(3, 20, 2);  // 10 % stray: a gap fill
  add(5, 10, 2);  // 20 %: a false fill
  // loop 8 added no point: it stays a false fill
  crass::quality::splitFalseFills(r, label, stray);
  CHECK(r.gap_fills == 1);
  CHECK(r.false_fills == 2);
  CHECK(r.gap_fills + r.false_fills == r.unmatched_filled.size());
  // Every point straying: all false fills.
  std::fill(stray.begin(), stray.end(), true);
  crass::quality::splitFalseFills(r, label, stray);
  CHECK(r.gap_fills == 0);
  CHECK(r.false_fills == 3);
}
