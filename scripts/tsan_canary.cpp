// Self-check of the ThreadSanitizer setup (scripts/sanitize.sh): an OpenMP reduction, which must
// pass, then an unsynchronised sum, which TSan must report. A setup that cannot see the race would
// let the threaded tests pass for the wrong reason; one that flags the reduction would cry wolf.
#include <cstdio>
#include <cstdlib>

int main(int argc, char**) {
    double a[1000];
    for (int i = 0; i < 1000; ++i) a[i] = i;
    double sum = 0;
#pragma omp parallel for num_threads(2) reduction(+ : sum)
    for (int i = 0; i < 1000; ++i) sum += a[i];
    if (argc > 1) {
#pragma omp parallel for num_threads(2)
        for (int i = 0; i < 1000; ++i) sum += a[i];  // the race
    }
    std::printf("%g\n", sum);
    return 0;
}
