#pragma once

#include <crass/filters/amd_estimation.h>

#include <pcl/search/search.h>

namespace crass {

/// The settings every crass filter shares, as a base next to its PCL base class:
/// the algorithm's `Parameters`, the AMD that AMD-relative lengths resolve against,
/// the search structure and the thread count.
template <typename PointT, typename ParametersT>
class FilterSettings {
public:
  using Parameters = ParametersT;
  using SearchPtr = typename pcl::search::Search<PointT>::Ptr;

  void
  setParameters(const Parameters& parameters)
  {
    parameters_ = parameters;
  }

  const Parameters&
  getParameters() const
  {
    return parameters_;
  }

  /// The AMD that AMD-relative lengths resolve against, cloud units; 0 (default)
  /// estimates it from the input (see `setAmdParameters`).
  void
  setAmd(double amd)
  {
    amd_ = amd;
  }

  /// The AMD used by the last run (given or estimated), 0 before or on failure.
  double
  getResolvedAmd() const
  {
    return resolved_amd_;
  }

  /// Sample size and seed of the AMD estimate.
  void
  setAmdParameters(const AmdParameters& parameters)
  {
    amd_parameters_ = parameters;
  }

  /// A search structure already holding the input cloud, shared with other stages;
  /// one is built over the finite points when none is given.
  void
  setSearchMethod(const SearchPtr& search)
  {
    search_ = search;
  }

  /// Threads for the parallel parts; 0 uses every core. The result never depends on it.
  void
  setNumberOfThreads(unsigned int threads)
  {
    threads_ = threads;
  }

protected:
  FilterSettings() = default;
  ~FilterSettings() = default;

  Parameters parameters_;
  AmdParameters amd_parameters_;
  double amd_ = 0.0;
  double resolved_amd_ = 0.0;
  SearchPtr search_;
  unsigned int threads_ = 0;
};

} // namespace crass
