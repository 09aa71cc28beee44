// OpenMP pragmas that vanish cleanly (no unknown-pragma warning) when OpenMP is off.
#pragma once

#ifdef _OPENMP
#include <omp.h>
#define MHBS_OMP(directive) _Pragma(#directive)
#else
#define MHBS_OMP(directive)
#endif

namespace mhbs {

/// Threads an OpenMP region will use (1 without OpenMP).
inline int max_threads() noexcept {
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

}  // namespace mhbs
