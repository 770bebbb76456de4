#pragma once

#ifdef _OPENMP
#include <omp.h>
#endif

namespace crass {

/// The thread count for a parallel region: `requested`, or every core for 0.
inline int
resolveThreads(unsigned int requested)
{
#ifdef _OPENMP
  return requested == 0 ? omp_get_num_procs() : static_cast<int>(requested);
#else
  (void)requested;
  return 1;
#endif
}

} // namespace crass
