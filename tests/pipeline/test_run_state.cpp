#include <crass/assess/artificial_cavities.h>
#include <crass/assess/synthetic.h>
#include <crass/pipeline/runner.h>

#include <pcl/common/io.h>

#include <catch2/catch.hpp>

namespace {

/// A 20k-point sphere with two disc cavities cut out, with normals, as a loaded scan.
crass::LoadedCloud
cutSphereScan()
{
  const auto sphere = crass::makeSphere(20000, crass::sphereRadiusForSpacing(20000, 1.0));
  const auto cut = crass::cutCavities(sphere, crass::randomDiscCavities(sphere, 2, 4.0, 6.0, 14.0, 7));
  crass::LoadedCloud scan;
  scan.cloud = std::make_shared<crass::PipelineCloud>();
  pcl::copyPointCloud(cut.kept, *scan.cloud);
  scan.has_normals = true;
  scan.format = "memory";
  return scan;
}

/// The run of `pipeline` (YAML stage list) on the cut sphere, one thread.
crass::RunState
runPipeline(const std::string& pipeline)
{
  crass::RunOptions options;
  options.threads = 1;
  return crass::runCloud(crass::parseConfig("pipeline:\n" + pipeline, "test.yaml"), cutSphereScan(), "sphere", options)
      .state;
}

} // namespace

TEST_CASE("a selection is current only while its cloud is the run's cloud", "[run_state]")
{
  crass::RunState state;
  state.cloud = std::make_shared<crass::PipelineCloud>();
  state.cloud->resize(3);
  CHECK(state.currentSelection() == nullptr);

  crass::SelectionResult result;
  result.cloud = state.cloud;
  result.boundary = {1};
  state.selection = result;
  REQUIRE(state.currentSelection() != nullptr);
  CHECK(state.currentSelection()->boundary == pcl::Indices{1});

  // Keeping every point still installs a new cloud: the selection stays, not current.
  state.keepPoints({0, 1, 2});
  CHECK(state.currentSelection() == nullptr);
  REQUIRE(state.selection);
  CHECK(state.selection->cloud->size() == 3);
  CHECK(state.selection->cloud != state.cloud);
}

TEST_CASE("a fill uses the selection of the cloud it fills and keeps it for the maps", "[run_state]")
{
  // boundary_selection then fill: the fill takes the stage's boundary (and method).
  const crass::RunState direct = runPipeline("  - stage: boundary_selection\n    method: paper\n  - stage: fill\n");
  REQUIRE(direct.selection);
  CHECK(direct.selection->method == crass::BoundaryMethod::Paper);
  CHECK(direct.selection->centroid_offsets.size() == direct.selection->cloud->size());
  CHECK(!direct.selection->loops.empty());
  CHECK(direct.selection->cloud->size() < direct.cloud->size()); // the fill added points
  CHECK(direct.currentSelection() == nullptr);
  CHECK(direct.cavity_reports.size() == direct.selection->loops.size());

  // A stage that changes the cloud between them: the fill runs its own selection
  // (robust, the fill's default) on the simplified cloud, and that one is kept.
  const crass::RunState stale = runPipeline("  - stage: boundary_selection\n    method: paper\n"
                                            "  - stage: simplification\n    min_distance: 1.2 amd\n"
                                            "  - stage: fill\n");
  REQUIRE(stale.selection);
  CHECK(stale.selection->method == crass::BoundaryMethod::Robust);
  CHECK(stale.selection->rim_maps);
  CHECK(stale.selection->cloud->size() < direct.selection->cloud->size());
  CHECK(!stale.selection->loops.empty());
}
