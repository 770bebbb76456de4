#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/pipeline/run_state.h>

namespace crass {

pcl::search::Search<PipelinePoint>::Ptr
RunState::search()
{
  // Keyed on the cloud object: every stage that changes points installs a new cloud.
  if (!search_ || search_cloud_ != cloud) {
    search_ = makeSearch<PipelinePoint>(cloud, finiteIndices(*cloud));
    search_cloud_ = cloud;
  }
  return search_;
}

void
RunState::replaceNormals(PipelineCloud::Ptr next)
{
  if (search_ && search_cloud_ == cloud)
    search_cloud_ = next;
  cloud = std::move(next); // the selection, keyed on the cloud object, is no longer current
}

void
RunState::keepPoints(const pcl::Indices& kept)
{
  auto next = std::make_shared<PipelineCloud>();
  next->reserve(kept.size());
  std::vector<int> next_labels;
  next_labels.reserve(kept.size());
  for (pcl::index_t i : kept) {
    next->push_back((*cloud)[static_cast<std::size_t>(i)]);
    next_labels.push_back(labels.empty() ? -1 : labels[static_cast<std::size_t>(i)]);
  }
  next->header = cloud->header;
  cloud = next;
  labels = std::move(next_labels);
}

const SelectionResult*
RunState::currentSelection() const
{
  return selection && selection->cloud == cloud ? &*selection : nullptr;
}

} // namespace crass
