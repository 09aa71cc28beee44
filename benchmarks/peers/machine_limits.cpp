// Machine limits for the roofline-style headroom estimate in docs/performance.md:
//   copy: STREAM-like copy b[i] = a[i] of 2^25 doubles (256 MiB per array), best of 10, counted as
//         16 bytes per element (read + write, STREAM's convention; write-allocate traffic not counted);
//   fma:  peak double FMA rate of the core: 12 independent 8-wide vector accumulators in registers,
//         2 flops per lane per FMA.
// Threads from OMP_NUM_THREADS. Compile:
//   g++ -O3 -march=native -fopenmp benchmarks/peers/machine_limits.cpp -o machine_limits
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double copy_bandwidth() {
    const std::size_t n = std::size_t(1) << 25;
    double* a = static_cast<double*>(std::aligned_alloc(64, n * sizeof(double)));
    double* b = static_cast<double*>(std::aligned_alloc(64, n * sizeof(double)));
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        a[i] = double(i);
        b[i] = 0;
    }
    double best = 1e30;
    for (int rep = 0; rep < 10; ++rep) {
        const double t0 = now();
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) b[i] = a[i];
        best = std::min(best, now() - t0);
    }
    volatile double sink = b[n / 2];
    (void)sink;
    std::free(a);
    std::free(b);
    return 16.0 * double(n) / best;
}

typedef double v8 __attribute__((vector_size(64)));

double fma_rate() {
    const long iters = 50'000'000;
    double total = 0;
    double best = 1e30;
    for (int rep = 0; rep < 3; ++rep) {
        const double t0 = now();
#pragma omp parallel reduction(+ : total)
        {
            v8 acc[12];
            for (int k = 0; k < 12; ++k) acc[k] = v8{} + double(k + omp_get_thread_num());
            const v8 m = v8{} + 0.999999, c = v8{} + 1e-9;
            for (long it = 0; it < iters; ++it)
                for (int k = 0; k < 12; ++k) acc[k] = acc[k] * m + c;
            v8 s = v8{};
            for (int k = 0; k < 12; ++k) s += acc[k];
            for (int l = 0; l < 8; ++l) total += s[l];
        }
        best = std::min(best, now() - t0);
    }
    volatile double sink = total;
    (void)sink;
    return double(iters) * 12 * 8 * 2 * omp_get_max_threads() / best;
}

}  // namespace

int main() {
    const double bw = copy_bandwidth();
    const double fl = fma_rate();
    std::printf("threads,%d,copy_GB_per_s,%.2f,peak_fma_GFLOP_per_s,%.1f\n", omp_get_max_threads(), bw * 1e-9, fl * 1e-9);
}
