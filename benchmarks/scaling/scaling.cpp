// Cost of a step against the amount of work (issue 5, item 3): time per step of the frictional
// scene against the particle count, for the three neighbour policies, and against the mean
// coordination number at a fixed particle count.
//
// A plain program (not Google Benchmark): each call prints one CSV row, and
// benchmarks/scaling/run_scaling.sh runs the sweep, writes benchmarks/results/scaling.csv and draws
// docs/scaling.svg. Built with the benchmarks (target `scaling`).
//
//   scaling pack N SEED FILE
//       generate_specimen(for_particles(N)) with that seed (multi-layer compaction, e_p = 0.27,
//       diameters 6.0-8.9 mm: include/mhbs/specimen) and write it to FILE.
//   scaling tile BASE K FILE
//       K copies of the packing BASE side by side (a grid of columns x rows close to BASE's aspect
//       ratio), in the generator's serpentine cell order (specimen::detail::spatially_ordered).
//   scaling run STUDY FILE POLICY TOUCHING [REPEATS=5] [TARGET_S=0.25] [WARMUP=200]
//       time per step of the frictional scene (mu 0.5, local damping 0.7, automatic dt = 0.8
//       dt_crit, rigid walls on the box) after an affine rescaling of the centres and the box
//       (radii kept) that gives TOUCHING touching contacts per disc (2 x overlapping pairs / N)
//       in the static packing: a scale below 1 compresses the packing. The scale is found by
//       bisection; TOUCHING <= 0 keeps the packing as it is. STUDY is only a label for the row.
//   POLICY: brute | cells | verlet
//       brute  = neighbour::brute_force (O(N^2), skin 0: every pair tested at every step)
//       cells  = neighbour::linked_cells (skin 0: rebuilt at every step, rows = touching pairs)
//       verlet = neighbour::linked_cells_with_skin (skin 1 mm, rebuilt when 2 x travel reaches the skin)
//
// Timing: one thread (settings.threads = 1; the script also sets OMP_NUM_THREADS=1). After the
// warm-up, a calibration run sets the steps per repeat so one repeat takes about TARGET_S; then
// REPEATS repeats are timed with a steady clock around run(steps). Printed row:
//   study,policy,discs,scale,touching_target,repeats,steps_per_repeat,median_s_per_step,
//   min_s_per_step,max_s_per_step,rows_per_disc,touching_per_disc,overlap_over_r,rebuilds_per_step,dt
// touching_per_disc (2 x rows with Fn > 0 / N) and overlap_over_r (mean overlap of those rows,
// Fn / kn, over the mean radius) are the means of their values before and after the timed repeats.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "mhbs/io/packing_file.hpp"
#include "common/packing_scale.hpp"
#include "mhbs/mhbs.hpp"
#include "mhbs/specimen/layered_compaction.hpp"

namespace {

template <class Neighbour>
using frictional_with = mhbs::simulation<mhbs::scene_config<double, mhbs::contact::frictional_law,
                                                            mhbs::integrate::damped_leapfrog, Neighbour,
                                                            mhbs::boundary::rigid_walls>>;

using mhbs_benchmarks::scale_for;
using mhbs_benchmarks::scaled;
using mhbs_benchmarks::static_touching;

/// (touching contacts per disc, mean overlap of the touching rows / mean radius).
template <class Scene>
std::pair<double, double> touching_per_disc(const Scene& sim) {
    std::size_t t = 0;
    double overlap = 0, r = 0;
    const auto& c = sim.contacts();
    const double kn = sim.parameters().contact.particle.kn;
    for (std::size_t k = 0; k < c.size(); ++k)
        if (c.fn[k] > 0) {
            ++t;
            overlap += double(c.fn[k]) / kn;
        }
    const auto& p = sim.particles();
    for (std::size_t q = 0; q < p.size(); ++q) r += double(p.r[q]);
    return {2.0 * double(t) / double(p.size()), t ? (overlap / double(t)) / (r / double(p.size())) : 0.0};
}

template <class Neighbour>
int time_steps(const std::string& study, const std::string& policy, const mhbs::packing& discs, double scale,
               double touching_target, int repeats, double target_s, long warmup) {
    using scene = frictional_with<Neighbour>;
    typename scene::settings s;
    s.threads = 1;
    scene sim(s, mhbs::boundary::rigid_walls::box(discs.box_x0, discs.box_y0, discs.box_x1, discs.box_y1), discs);
    sim.run(warmup);
    using clock = std::chrono::steady_clock;
    // Calibration: steps until 0.2 TARGET_S has passed (at least one).
    long calib = 0;
    const auto c0 = clock::now();
    double elapsed = 0;
    while (elapsed < 0.2 * target_s) {
        sim.step();
        ++calib;
        elapsed = std::chrono::duration<double>(clock::now() - c0).count();
    }
    const long steps = std::max(1L, long(target_s / (elapsed / double(calib))));
    const auto before = touching_per_disc(sim);
    const auto rebuilds0 = sim.rebuild_count();
    std::vector<double> per_step;
    for (int r = 0; r < repeats; ++r) {
        const auto t0 = clock::now();
        sim.run(steps);
        per_step.push_back(std::chrono::duration<double>(clock::now() - t0).count() / double(steps));
    }
    const auto after = touching_per_disc(sim);
    const double touching = 0.5 * (before.first + after.first), overlap = 0.5 * (before.second + after.second);
    const double rebuilds = double(sim.rebuild_count() - rebuilds0) / (double(steps) * repeats);
    std::vector<double> sorted = per_step;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t m = sorted.size();
    const double median = m % 2 ? sorted[m / 2] : 0.5 * (sorted[m / 2 - 1] + sorted[m / 2]);
    fmt::print("{},{},{},{:.8f},{},{},{},{:.6e},{:.6e},{:.6e},{:.4f},{:.4f},{:.4g},{:.4g},{:.6g}\n", study, policy,
               discs.size(), scale, touching_target, repeats, steps, median, sorted.front(), sorted.back(),
               double(sim.contacts().size()) / double(discs.size()), touching, overlap, rebuilds, sim.dt());
    return 0;
}

int dispatch(const std::string& study, const std::string& policy, const mhbs::packing& discs, double scale,
             double touching_target, int repeats, double target_s, long warmup) {
    if (policy == "brute")
        return time_steps<mhbs::neighbour::brute_force>(study, policy, discs, scale, touching_target, repeats, target_s, warmup);
    if (policy == "cells")
        return time_steps<mhbs::neighbour::linked_cells>(study, policy, discs, scale, touching_target, repeats, target_s, warmup);
    if (policy == "verlet")
        return time_steps<mhbs::neighbour::linked_cells_with_skin>(study, policy, discs, scale, touching_target, repeats, target_s, warmup);
    fmt::print(stderr, "scaling: unknown policy '{}' (brute | cells | verlet)\n", policy);
    return 2;
}

int usage(const char* self) {
    fmt::print(stderr,
               "usage: {0} pack N SEED FILE\n"
               "       {0} tile BASE K FILE\n"
               "       {0} run STUDY FILE brute|cells|verlet TOUCHING [REPEATS=5] [TARGET_S=0.25] [WARMUP=200]\n",
               self);
    return 2;
}

/// K copies of a packing side by side on a grid of columns x rows chosen so the whole box is
/// closest to the base's aspect ratio, then put in the generator's serpentine cell order.
mhbs::packing tiled(const mhbs::packing& base, int k) {
    const double w = base.box_x1 - base.box_x0, h = base.box_y1 - base.box_y0;
    int cols = 1;
    double best = 1e300;
    for (int c = 1; c <= k; ++c) {
        if (k % c) continue;
        const double aspect = (c * w) / ((k / c) * h), miss = std::abs(std::log(aspect / (w / h)));
        if (miss < best) {
            best = miss;
            cols = c;
        }
    }
    const int rows = k / cols;
    mhbs::packing p;
    p.box_x0 = 0;
    p.box_y0 = 0;
    p.box_x1 = cols * w;
    p.box_y1 = rows * h;
    double r_max = 0;
    for (int a = 0; a < rows; ++a)
        for (int b = 0; b < cols; ++b)
            for (std::size_t q = 0; q < base.size(); ++q) {
                p.add(b * w + base.x[q] - base.box_x0, a * h + base.y[q] - base.box_y0, base.r[q]);
                r_max = std::max(r_max, base.r[q]);
            }
    return mhbs::specimen::detail::spatially_ordered(p, 4.0 * r_max);
}

}  // namespace

int main(int argc, char** argv) try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "pack" && argc == 5) {
        auto settings = mhbs::specimen::generation_settings::for_particles(std::size_t(std::atol(argv[2])));
        settings.seed = std::uint64_t(std::atoll(argv[3]));
        settings.threads = 1;
        const auto t0 = std::chrono::steady_clock::now();
        const auto spec = mhbs::specimen::generate_specimen(settings);
        const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        mhbs::io::write_packing(argv[4], spec.discs);
        const auto [lo, hi] = std::minmax_element(spec.layer_void_ratios.begin(), spec.layer_void_ratios.end());
        fmt::print(stderr,
                   "scaling: {} discs in {:.1f} s ({} steps), void ratio {:.4f}, layers {:.4f} to {:.4f}, "
                   "max overlap {:.3g} r_mean, static touching {:.3f}\n",
                   spec.discs.size(), sec, spec.steps, spec.void_ratio, *lo, *hi, spec.max_overlap,
                   static_touching(spec.discs));
        return 0;
    }
    if (mode == "tile" && argc == 5) {
        const auto p = tiled(mhbs::io::read_packing(argv[2]), std::atoi(argv[3]));
        mhbs::io::write_packing(argv[4], p);
        fmt::print(stderr, "scaling: {} discs, box {:.4f} x {:.4f} m, static touching {:.3f}\n", p.size(),
                   p.box_x1 - p.box_x0, p.box_y1 - p.box_y0, static_touching(p));
        return 0;
    }
    if (mode == "run" && argc >= 6) {
        const auto base = mhbs::io::read_packing(argv[3]);
        const double target = std::atof(argv[5]);
        const double s = target > 0 ? scale_for(base, target) : 1.0;
        return dispatch(argv[2], argv[4], target > 0 ? scaled(base, s) : base, s, target,
                        argc > 6 ? std::atoi(argv[6]) : 5, argc > 7 ? std::atof(argv[7]) : 0.25,
                        argc > 8 ? std::atol(argv[8]) : 200);
    }
    return usage(argv[0]);
} catch (const std::exception& e) {
    fmt::print(stderr, "scaling: {}\n", e.what());
    return 1;
}
