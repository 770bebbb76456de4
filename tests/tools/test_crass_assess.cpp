#include "cli_fixture.h"

#include <catch2/catch.hpp>

#include <filesystem>

using crass::test::Sandbox;

namespace {

void
checkMeasures(const YAML::Node& node)
{
  for (const char* key :
       {"coverage", "density_ratio", "spill", "originals_changed", "paper_error", "shape_error", "normal_jump"}) {
    INFO(key);
    REQUIRE(node[key]);
    for (const char* stat : {"min", "max", "mean", "median", "p95"})
      CHECK(node[key][stat]);
  }
  REQUIRE(node["sampling_density"]);
  CHECK(node["sampling_density"]["value"].as<double>() >= 0.0);
  CHECK(node["normal_jump"]["rim_points"].as<double>() >= 0.0);
  for (const char* key : {"off_surface", "past_rim"}) {
    INFO(key);
    REQUIRE(node[key]);
    CHECK(node[key]["count"].as<double>() >= 0.0);
  }
  CHECK(node["off_surface"]["value"].as<double>() >= 0.0);
  CHECK(node["off_surface"]["value"].as<double>() <= 1.0);
}

/// An ascii PLY mesh: an n x n vertex grid at spacing 1 in z = 0 with the vertices of
/// [lo, hi]^2 (and their triangles) left out, and the cloud of those vertices; with
/// `normals`, each vertex has the normal +z.
std::string
gridMeshWithHole(int n, int lo, int hi, std::size_t& vertices, bool normals = false)
{
  std::vector<int> index(std::size_t(n * n), -1);
  std::string v, f;
  int count = 0, faces = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (!(i >= lo && i <= hi && j >= lo && j <= hi)) {
        index[std::size_t(j * n + i)] = count++;
        v += std::to_string(i) + " " + std::to_string(j) + (normals ? " 0 0 0 1\n" : " 0\n");
      }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = index[std::size_t(j * n + i)], b = index[std::size_t(j * n + i + 1)],
                c = index[std::size_t((j + 1) * n + i)], d = index[std::size_t((j + 1) * n + i + 1)];
      if (a < 0 || b < 0 || c < 0 || d < 0)
        continue;
      f += "4 " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(d) + " " + std::to_string(c) +
           "\n";
      ++faces;
    }
  vertices = std::size_t(count);
  return "ply\nformat ascii 1.0\nelement vertex " + std::to_string(count) +
         "\nproperty float x\nproperty float y\nproperty float z\n" +
         (normals ? "property float nx\nproperty float ny\nproperty float nz\n" : "") + "element face " +
         std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n" + v + f;
}

} // namespace

TEST_CASE("crass synth, cut, fill and assess chained on a small sphere", "[cli][assess]")
{
  Sandbox box;
  auto r = box.crass("synth sphere -o sphere.ply --points 30000");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("30000 points") != std::string::npos);

  r = box.crass("cut sphere.ply -o cut.ply --truth truth.ply --cavities cavities.json --random 3 "
                "--radius 5amd:7amd --seed 4");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const crass::LoadedCloud cut = crass::loadCloud(box.path("cut.ply"));
  const crass::LoadedCloud truth = crass::loadCloud(box.path("truth.ply"));
  CHECK(cut.cloud->size() + truth.cloud->size() == 30000);
  CHECK(truth.has_normals);
  REQUIRE(truth.cavity.size() == truth.cloud->size());
  const YAML::Node list = YAML::LoadFile(box.path("cavities.json"));
  REQUIRE(list["cavities"].size() == 3);
  std::size_t listed = 0;
  for (const YAML::Node& c : list["cavities"]) {
    listed += c["points"].as<std::size_t>();
    CHECK(c["centre"].size() == 3);
    CHECK(c["radii"].size() == 2);
  }
  CHECK(listed == truth.cloud->size());

  r = box.crass("fill cut.ply -o filled.ply --quiet");
  INFO(r.output);
  REQUIRE(r.status == 0);

  r = box.crass("assess --cut cut.ply --truth truth.ply --cavities cavities.json --filled filled.ply "
                "--json report.json --analytic sphere:100");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("median") != std::string::npos);
  const YAML::Node report = YAML::LoadFile(box.path("report.json"));
  checkMeasures(report);
  REQUIRE(report["cavities"].size() == 3);
  for (const YAML::Node& c : report["cavities"])
    checkMeasures(c);
  CHECK(report["new_points_from"].as<std::string>() == "cavity labels");
  CHECK(report["coverage"]["value"].as<double>() > 0.9);
  CHECK(report["paper_error"]["mean"].as<double>() < 1.0);
  CHECK(report["shape_error"]["mean"].as<double>() < 0.5);
  CHECK(report["originals_changed"]["count"].as<int>() == 0);
  CHECK(report["density_ratio"]["value"].as<double>() > 0.5);
  CHECK(report["shape_error"]["cavities"].as<int>() == 3);
  CHECK(report["shape_error"]["cavity_median"].as<double>() < 0.5);
  CHECK(report["shape_error"]["p95"].as<double>() >= report["shape_error"]["median"].as<double>());
  CHECK(report["sampling_density"]["value"].as<double>() > 0.5);
  CHECK(report["sampling_density"]["value"].as<double>() < 2.0);
  CHECK(report["normal_jump"]["count"].as<double>() > 0.0);
  CHECK(report["normal_jump"]["median"].as<double>() < 10.0);
  CHECK(report["normal_jump"]["cavity_median"].as<double>() < 10.0);
  CHECK(r.output.find("per-cavity median") != std::string::npos);
  CHECK(r.output.find("normal jump at the rim") != std::string::npos);

  // The same centre and radius spelt with the radius last measure the same.
  r = box.crass("assess --cut cut.ply --truth truth.ply --cavities cavities.json --filled filled.ply "
                "--json last.json --analytic sphere:0,0,0,100 --quiet");
  REQUIRE(r.status == 0);
  CHECK(YAML::LoadFile(box.path("last.json"))["shape_error"]["mean"].as<double>() ==
        report["shape_error"]["mean"].as<double>());

  // Without the cavity list the truth's groups are the cavities.
  r = box.crass("assess --cut cut.ply --truth truth.ply --filled filled.ply --json plain.json --quiet");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const YAML::Node plain = YAML::LoadFile(box.path("plain.json"));
  CHECK(plain["cavities"].size() == 3);
  CHECK(plain["coverage"]["value"].as<double>() == report["coverage"]["value"].as<double>());

  // The cut itself as the "fill": nothing covered.
  r = box.crass("assess --cut cut.ply --truth truth.ply --filled cut.ply --json empty.json --quiet");
  REQUIRE(r.status == 0);
  CHECK(YAML::LoadFile(box.path("empty.json"))["coverage"]["value"].as<double>() == 0.0);
}

TEST_CASE("crass cut --at removes the facing sheet around given centres", "[cli][assess]")
{
  Sandbox box;
  REQUIRE(box.crass("synth plane -o plane.xyz --points 20000 --quiet").status == 0);
  const auto r = box.crass("cut plane.xyz -o cut.pcd --truth truth.ply --cavities c.json --at 40,40,0:8 "
                           "--at 90,60,0:10,5 --at 50,100,0:9:blob --quiet");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const YAML::Node list = YAML::LoadFile(box.path("c.json"));
  REQUIRE(list["cavities"].size() == 3);
  CHECK(list["cavities"][0]["shape"].as<std::string>() == "disc");
  CHECK(list["cavities"][1]["shape"].as<std::string>() == "ellipse");
  CHECK(list["cavities"][2]["shape"].as<std::string>() == "blob");
  const crass::LoadedCloud truth = crass::loadCloud(box.path("truth.ply"));
  const crass::LoadedCloud cut = crass::loadCloud(box.path("cut.pcd"));
  CHECK(truth.cloud->size() + cut.cloud->size() == crass::loadCloud(box.path("plane.xyz")).cloud->size());
  CHECK(double(truth.cloud->size()) > 0.8 * (64.0 + 50.0 + 81.0) * EIGEN_PI / 0.866);
}

TEST_CASE("crass synth body writes a closed torso with normals", "[cli][assess]")
{
  Sandbox box;
  const auto r = box.crass("synth body -o body.ply --points 20000 --relax 4 --noise 0.25 --seed 2");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("landmark navel") != std::string::npos);
  const crass::LoadedCloud body = crass::loadCloud(box.path("body.ply"));
  CHECK(body.cloud->size() == 20000);
  CHECK(body.has_normals);
}

TEST_CASE("crass assess --plots writes PNG files", "[cli][assess]")
{
  Sandbox box;
  REQUIRE(box.crass("synth sphere -o s.ply --points 30000 --quiet").status == 0);
  REQUIRE(box.crass("cut s.ply -o cut.ply --truth t.ply --cavities c.json --at 0,0,100:12 --quiet").status == 0);
  REQUIRE(box.crass("fill cut.ply -o f.ply --quiet").status == 0);
  const auto r = box.crass("assess --cut cut.ply --truth t.ply --filled f.ply --plots plots --quiet");
  if (r.status != 0 && r.output.find("X display") != std::string::npos) {
    WARN("skipped: " << r.output);
    return;
  }
  if (r.status == 2 && r.output.find("without VTK") != std::string::npos) {
    WARN("skipped: " << r.output);
    return;
  }
  INFO(r.output);
  REQUIRE(r.status == 0);
  for (const char* png : {"overall_histogram.png", "overall_map.png", "cavity_0_histogram.png", "cavity_0_map.png"}) {
    INFO(png);
    REQUIRE(box.exists(std::string("plots/") + png));
    CHECK(std::filesystem::file_size(box.path(std::string("plots/") + png)) > 1000);
  }
}

TEST_CASE("crass synth, cut and assess reject bad usage", "[cli][assess]")
{
  Sandbox box;
  CHECK(box.crass("synth cube -o x.ply").status == 2);
  CHECK(box.crass("synth sphere").status == 2);
  REQUIRE(box.crass("synth sphere -o s.ply --points 5000 --quiet").status == 0);
  CHECK(box.crass("cut s.ply -o c.ply --truth t.ply --cavities c.json").status == 2);
  CHECK(box.crass("cut s.ply -o c.ply --truth t.ply --cavities c.json --at 1,2:3").status == 2);
  CHECK(box.crass("cut s.ply -o c.ply --truth t.ply --cavities c.json --random 2").status == 2);
  CHECK(box.crass("assess --cut s.ply --truth s.ply").status == 2);
  // A truth without the cavity field.
  const auto r = box.crass("assess --cut s.ply --truth s.ply --filled s.ply");
  CHECK(r.status == 2);
  CHECK(r.output.find("cavity") != std::string::npos);
  CHECK(box.crass("assess --cut s.ply --truth s.ply --filled s.ply --analytic cone:3").status == 2);
  CHECK(box.crass("assess --cut s.ply --truth s.ply --filled s.ply --analytic cylinder:1,2").status == 2);
  const auto both = box.crass("assess --cut s.ply --truth s.ply --filled s.ply --analytic sphere:1 --surface s.ply");
  CHECK(both.status == 2);
  CHECK(both.output.find("choose one") != std::string::npos);
  const auto faceless = box.crass("assess --cut s.ply --truth s.ply --filled s.ply --surface s.ply");
  CHECK(faceless.status == 2);
  CHECK(faceless.output.find("no faces") != std::string::npos);
}

TEST_CASE("crass synth cylinder, cut, fill and assess against the analytic cylinder", "[cli][assess]")
{
  Sandbox box;
  auto r = box.crass("synth cylinder -o cyl.ply --points 40000 --radius 20 --length 80");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const crass::LoadedCloud cylinder = crass::loadCloud(box.path("cyl.ply"));
  CHECK(cylinder.has_normals);
  CHECK(std::abs(double(cylinder.cloud->size()) - 40000.0) < 1000.0);
  for (const auto& p : *cylinder.cloud) {
    CHECK(std::abs(std::hypot(p.x, p.y) - 20.0) < 1e-3);
    CHECK(std::abs(p.z) <= 40.0 + 1e-3);
  }
  REQUIRE(box.crass("cut cyl.ply -o cut.ply --truth t.ply --cavities c.json --at 20,0,0:4 --quiet").status == 0);
  REQUIRE(box.crass("fill cut.ply -o f.ply --quiet").status == 0);
  r = box.crass("assess --cut cut.ply --truth t.ply --cavities c.json --filled f.ply --json r.json "
                "--analytic cylinder:0,0,0,0,0,1,20 --quiet");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const YAML::Node report = YAML::LoadFile(box.path("r.json"));
  CHECK(report["shape_reference"].as<std::string>().find("analytic cylinder r=20") == 0);
  CHECK(report["shape_error"]["mean"].as<double>() < 0.5);
  CHECK(box.crass("synth cylinder -o x.ply --length 0").status == 2);
  CHECK(box.crass("synth plane -o x.ply --length 3").status == 2);
}

TEST_CASE("crass assess --surface measures the shape error against the scan's faces", "[cli][assess]")
{
  Sandbox box;
  // A flat grid mesh (no hole), a disc cut out of its vertices, refilled 0.5 above.
  std::size_t vertices = 0;
  box.write("grid.ply", gridMeshWithHole(30, 100, 100, vertices, true));
  REQUIRE(vertices == 900);
  REQUIRE(box.crass("cut grid.ply -o cut.ply --truth t.ply --cavities c.json --at 15,15,0:5 --quiet").status == 0);
  const crass::LoadedCloud truth = crass::loadCloud(box.path("t.ply"));
  const crass::LoadedCloud cut = crass::loadCloud(box.path("cut.ply"));
  std::string xyz;
  for (const auto& p : *cut.cloud)
    xyz += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
  for (const auto& p : *truth.cloud)
    xyz += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z + 0.5f) + "\n";
  box.write("filled.xyz", xyz);
  const auto r = box.crass("assess --cut cut.ply --truth t.ply --filled filled.xyz --surface grid.ply --amd 1 "
                           "--json r.json");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const YAML::Node report = YAML::LoadFile(box.path("r.json"));
  CHECK(report["shape_reference"].as<std::string>() == "mesh of 1682 triangles");
  CHECK(report["surface"].as<std::string>() == "grid.ply (faces)");
  CHECK(report["shape_error"]["mean"].as<double>() == Approx(0.5).margin(1e-4));
  CHECK(report["shape_error"]["cavity_median"].as<double>() == Approx(0.5).margin(1e-4));
}

TEST_CASE("crass assess --mesh measures a fill of a mesh's real hole", "[cli][assess]")
{
  Sandbox box;
  std::size_t vertices = 0;
  const std::string mesh = gridMeshWithHole(40, 15, 24, vertices);
  box.write("mesh.ply", mesh);
  // The fill: the vertices in order, then the hole sampled at spacing 1 (XYZ, no labels).
  std::string filled;
  for (std::size_t pos = mesh.find("end_header\n") + 11, k = 0; k < vertices; ++k) {
    const std::size_t end = mesh.find('\n', pos);
    filled += mesh.substr(pos, end - pos + 1);
    pos = end + 1;
  }
  for (int y = 15; y <= 24; ++y)
    for (int x = 15; x <= 24; ++x)
      filled += std::to_string(x) + " " + std::to_string(y) + " 0.1\n";
  box.write("filled.xyz", filled);
  auto r = box.crass("assess --mesh mesh.ply --filled filled.xyz --json m.json");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("outer rim") != std::string::npos);
  const YAML::Node m = YAML::LoadFile(box.path("m.json"));
  CHECK(m["holes"].as<int>() == 1);
  CHECK(m["holes_filled"].as<int>() == 1);
  CHECK(m["new_points"].as<int>() == 100);
  CHECK(m["false_fill"].as<int>() == 0);
  CHECK(m["past_rim"].as<int>() == 0);
  REQUIRE(m["loops"].size() == 2);
  CHECK(m["loops"][0]["kind"].as<std::string>() == "outer rim");
  CHECK(m["loops"][1]["coverage"].as<double>() > 0.9);

  // crass fill's own output on the mesh: whatever it does, the numbers are sane.
  r = box.crass("fill mesh.ply -o f.ply --quiet");
  REQUIRE(r.status == 0);
  r = box.crass("assess --mesh mesh.ply --filled f.ply --json f.json --quiet");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const YAML::Node f = YAML::LoadFile(box.path("f.json"));
  CHECK(f["new_points_from"].as<std::string>() == "cavity labels");
  CHECK(f["coverage"].as<double>() >= 0.0);
  CHECK(f["coverage"].as<double>() <= 1.0);
  CHECK(f["in_holes"].as<int>() + f["on_faces"].as<int>() + f["false_fill"].as<int>() == f["new_points"].as<int>());
  CHECK(f["past_rim"].as<int>() <= f["false_fill"].as<int>());
}

TEST_CASE("crass assess --mesh rejects bad input with one line naming the file", "[cli][assess]")
{
  Sandbox box;
  REQUIRE(box.crass("synth plane -o plane.ply --points 2000 --quiet").status == 0);
  auto r = box.crass("assess --mesh plane.ply --filled plane.ply");
  CHECK(r.status == 2);
  CHECK(r.output.find("plane.ply has no faces") != std::string::npos);
  r = box.crass("assess --mesh missing.ply --filled plane.ply");
  CHECK(r.status == 1);
  CHECK(r.output.find("missing.ply") != std::string::npos);
  box.write("bad.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                       "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                       "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  r = box.crass("assess --mesh bad.ply --filled plane.ply");
  CHECK(r.status == 1);
  CHECK(r.output.find("bad.ply") != std::string::npos);
  CHECK(r.output.find("out of range") != std::string::npos);
  CHECK(box.crass("assess --mesh plane.ply --cut plane.ply --filled plane.ply").status == 2);
  CHECK(box.crass("assess --mesh plane.ply").status == 2);
}

TEST_CASE("crass cut --link follows scan lines that the default link breaks", "[cli][assess]")
{
  Sandbox box;
  REQUIRE(box.crass("synth body -o lines.ply --points 40000 --sampling scanlines --quiet").status == 0);
  const std::string cut = "cut lines.ply -o cut.ply --truth truth.ply --cavities c.json --at 0,-120,300:8amd";
  REQUIRE(box.crass(cut + " --quiet").status == 0);
  const std::size_t by_default = YAML::LoadFile(box.path("c.json"))["cavities"][0]["points"].as<std::size_t>();
  REQUIRE(box.crass(cut + " --link 3amd --quiet").status == 0);
  const std::size_t linked = YAML::LoadFile(box.path("c.json"))["cavities"][0]["points"].as<std::size_t>();
  INFO("default link: " << by_default << " points, --link 3amd: " << linked);
  // An 8 AMD disc at this sampling holds about pi 8^2 / (2.5 x 1) ~ 80 points.
  CHECK(linked >= 2 * by_default);
  CHECK(linked >= 50);

  const auto bad = box.crass(cut + " --link 0");
  CHECK(bad.status == 2);
  CHECK(bad.output.find("--link") != std::string::npos);
}
