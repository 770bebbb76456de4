#pragma once

#include <crass/filters/amd_estimation.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>

#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/search/search.h>

#include <string>

namespace crass {

/// The settings every crass filter shares, as a base next to its PCL base class:
/// the algorithm's `Parameters`, the AMD that AMD-relative lengths resolve against,
/// the search structure and the thread count.
template <typename PointT, typename ParametersT>
class FilterSettings {
public:
  using Parameters = ParametersT;
  using SearchPtr = typename pcl::search::Search<PointT>::Ptr;
  using CloudConstPtr = typename pcl::PointCloud<PointT>::ConstPtr;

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

  /// The search given by `setSearchMethod`, else one built over the finite points of
  /// `input`: `finite` when the caller has them, found here when null.
  SearchPtr
  searchFor(const CloudConstPtr& input, const pcl::Indices* finite = nullptr) const
  {
    if (search_)
      return search_;
    if (finite)
      return makeSearch<PointT>(input, *finite);
    return makeSearch<PointT>(input, finiteIndices(*input));
  }

  /// The start every filter shares once its input is accepted: sets `resolved_amd_` to
  /// the AMD given by `setAmd` or, when none was, to the estimate over the finite points
  /// of `input` (0 when it cannot be estimated), and returns the search (`searchFor`)
  /// it used. The finite points are `finite` when the caller has them, else found
  /// only when something has to be built or estimated.
  SearchPtr
  resolveSearchAndAmd(const CloudConstPtr& input, const pcl::Indices* finite = nullptr)
  {
    pcl::Indices found;
    if (!finite && (!search_ || !(amd_ > 0.0))) {
      found = finiteIndices(*input);
      finite = &found;
    }
    SearchPtr search = searchFor(input, finite);
    resolved_amd_ = amd_ > 0.0 ? amd_ : estimateAmd(*input, *finite, *search, amd_parameters_);
    return search;
  }

  /// `resolved_amd_` alone, for a filter that searches its own subset: the given AMD,
  /// or the estimate over the finite points of `input` with `searchFor`.
  void
  resolveAmd(const CloudConstPtr& input)
  {
    resolved_amd_ = amd_;
    if (!(resolved_amd_ > 0.0)) {
      const pcl::Indices finite = finiteIndices(*input);
      resolved_amd_ = estimateAmd(*input, finite, *searchFor(input, &finite), amd_parameters_);
    }
  }

  /// True when `resolved_amd_` is positive; else logs the filter's PCL_ERROR (`filter`
  /// is its class name) and returns false.
  bool
  acceptAmd(const std::string& filter) const
  {
    if (resolved_amd_ > 0.0)
      return true;
    PCL_ERROR("[crass::%s::applyFilter] Cannot estimate the average minimum distance (all points "
              "duplicated?); output left unchanged.\n",
              filter.c_str());
    return false;
  }

  Parameters parameters_;
  AmdParameters amd_parameters_;
  double amd_ = 0.0;
  double resolved_amd_ = 0.0;
  SearchPtr search_;
  unsigned int threads_ = 0;
};

} // namespace crass
