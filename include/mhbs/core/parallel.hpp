// OpenMP pragmas that vanish cleanly (no unknown-pragma warning) when OpenMP is off.
#pragma once

#include <cstddef>

#ifdef _OPENMP
#include <omp.h>
#define MHBS_OMP(directive) _Pragma(#directive)
#else
#define MHBS_OMP(directive)
#endif

namespace mhbs {

/// Below this many items a loop runs on one thread: waking a team costs more than the work, and on
/// a shared machine a waiting thread can stall the step (measured: 13 s instead of 1.2 s for a
/// 1,500-disc generation with 2 threads on a loaded 2-core machine, and 87 % of a 1,500-disc
/// biaxial run's samples inside libgomp's barrier spin at 2,048).
inline constexpr std::size_t parallel_threshold = 8192;

/// Threads an OpenMP region will use (1 without OpenMP).
inline int max_threads() noexcept {
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

/// The OpenMP thread count of the calling thread for one scope, restored at its end: a
/// simulation's `threads` setting applies to its own work and never leaks into the host
/// program's other parallel regions. threads <= 0 leaves the runtime's setting alone.
class thread_scope {
public:
    explicit thread_scope(int threads) noexcept {
#ifdef _OPENMP
        if (threads > 0 && threads != omp_get_max_threads()) {
            saved_ = omp_get_max_threads();
            omp_set_num_threads(threads);
        }
#else
        (void)threads;
#endif
    }
    ~thread_scope() {
#ifdef _OPENMP
        if (saved_ > 0) omp_set_num_threads(saved_);
#endif
    }
    thread_scope(const thread_scope&) = delete;
    thread_scope& operator=(const thread_scope&) = delete;

private:
    int saved_ = 0;
};

}  // namespace mhbs
