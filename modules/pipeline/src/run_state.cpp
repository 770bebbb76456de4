#include <crass/pipeline/run_state.h>

namespace crass {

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
  boundary_current = false;
}

} // namespace crass
