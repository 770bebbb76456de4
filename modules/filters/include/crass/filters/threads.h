#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace crass {

/// The largest thread count a filter accepts: 4 x the hardware threads (at least 4).
/// Larger requests (setNumberOfThreads(100000) overflows the OpenMP runtime's stacks)
/// are capped to it.
inline unsigned int
maxThreads()
{
  return 4u * std::max(1u, std::thread::hardware_concurrency());
}

/// The thread count for a parallel region: `requested` capped to maxThreads(), or
/// every core for 0.
inline int
resolveThreads(unsigned int requested)
{
#ifdef _OPENMP
  return requested == 0 ? omp_get_num_procs() : static_cast<int>(std::min(requested, maxThreads()));
#else
  (void)requested;
  return 1;
#endif
}

/// Carries an exception out of an OpenMP region: one that leaves a parallel region
/// calls std::terminate (a bad_alloc in a worker thread would abort the process).
/// Every iteration runs through `run`, which keeps the first exception and makes the
/// remaining iterations no-ops; after the region, `rethrow` throws it on the calling
/// thread.
///
/// \code
/// crass::ParallelErrors errors;
/// #pragma omp parallel for
/// for (int i = 0; i < n; ++i)
///   errors.run([&] { out[i] = work(i); });
/// errors.rethrow();
/// \endcode
class ParallelErrors {
public:
  template <typename Function>
  void
  run(Function&& function) noexcept
  {
    if (failed_.load(std::memory_order_relaxed))
      return;
    try {
      function();
    }
    catch (...) {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!first_)
        first_ = std::current_exception();
      failed_.store(true, std::memory_order_relaxed);
    }
  }

  /// Throws the first exception caught, if any; call it after the parallel region.
  void
  rethrow() const
  {
    if (first_)
      std::rethrow_exception(first_);
  }

private:
  std::mutex mutex_;
  std::exception_ptr first_;
  std::atomic<bool> failed_{false};
};

} // namespace crass
