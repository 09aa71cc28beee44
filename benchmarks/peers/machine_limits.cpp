// Machine limits for docs/performance.md ("The machine", "Distance to the roofline, per scene"):
//   copy: STREAM-like copy b[i] = a[i] of 2^25 doubles (256 MiB per array, memory-resident), best of
//         10, counted as 16 bytes per element (read + write, STREAM's convention; write-allocate
//         traffic not counted); with an argument BYTES, also the same copy over two arrays of
//         BYTES / 2 in all (a kernel's working set: cache-resident when it fits), best of many;
//   fma:  peak double FMA rate of the core: 12 independent vector accumulators of the core's width
//         (8 doubles with AVX-512, else 4) in registers,
//         2 flops per lane per FMA.
// Threads from OMP_NUM_THREADS. Compile:
//   g++ -O3 -march=native -fopenmp benchmarks/peers/machine_limits.cpp -o machine_limits
//   machine_limits [BYTES]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double copy_bandwidth(std::size_t n) {
    double* a = static_cast<double*>(std::aligned_alloc(64, n * sizeof(double)));
    double* b = static_cast<double*>(std::aligned_alloc(64, n * sizeof(double)));
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        a[i] = double(i);
        b[i] = 0;
    }
    // Small arrays: enough repeats for about 0.5 s of copying, so the best is not one lucky pass.
    const int reps = int(std::clamp(5.0e8 / (16.0 * double(n)), 10.0, 1.0e5));
    double best = 1e30;
    for (int rep = 0; rep < reps; ++rep) {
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

// The core's own vector width: a 64-byte type on an AVX2 core is split in two, and 12 of them no
// longer fit in its 16 registers (the loop then spills and measures memory, not the FMA units).
#ifdef __AVX512F__
constexpr int lanes = 8;
#else
constexpr int lanes = 4;
#endif
typedef double vec __attribute__((vector_size(8 * lanes)));

double fma_rate() {
    const long iters = 50'000'000;
    double total = 0;
    double best = 1e30;
    for (int rep = 0; rep < 3; ++rep) {
        const double t0 = now();
#pragma omp parallel reduction(+ : total)
        {
            vec acc[12];
            for (int k = 0; k < 12; ++k) acc[k] = vec{} + double(k + omp_get_thread_num());
            const vec m = vec{} + 0.999999, c = vec{} + 1e-9;
            for (long it = 0; it < iters; ++it)
                for (int k = 0; k < 12; ++k) acc[k] = acc[k] * m + c;
            vec s = vec{};
            for (int k = 0; k < 12; ++k) s += acc[k];
            for (int l = 0; l < lanes; ++l) total += s[l];
        }
        best = std::min(best, now() - t0);
    }
    volatile double sink = total;
    (void)sink;
    return double(iters) * 12 * lanes * 2 * omp_get_max_threads() / best;
}

}  // namespace

int main(int argc, char** argv) {
    const double bw = copy_bandwidth(std::size_t(1) << 25);
    const double fl = fma_rate();
    std::printf("threads,%d,copy_GB_per_s,%.2f,peak_fma_GFLOP_per_s,%.1f", omp_get_max_threads(), bw * 1e-9, fl * 1e-9);
    if (argc > 1) {
        const double bytes = std::atof(argv[1]);
        const std::size_t n = std::max<std::size_t>(1024, std::size_t(bytes / 16.0));
        std::printf(",working_set_bytes,%zu,working_set_copy_GB_per_s,%.2f", 16 * n, copy_bandwidth(n) * 1e-9);
    }
    std::printf("\n");
}
