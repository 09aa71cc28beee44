// Stability at the extremes, study rows (issue 5, item 4). A plain program; each call prints CSV
// rows, and benchmarks/stability/run_stability.sh collects them into benchmarks/results/stability.csv.
// Built with the benchmarks (target `stability`).
//
//   stability dtlimit N SEED ALPHA WALL_KN [STEPS=20000] [TOUCHING=3.5] [V0=0.01]
//       Largest stable dt / dt_crit (time_step_mode::fixed_unguarded) of the frictional law
//       (mu 0.5) on a dense packing: the library's generator (generate_specimen(for_particles(N)),
//       e_p 0.27, seed SEED), compressed affinely to TOUCHING static touching contacts per disc,
//       settled (local damping 0.7, automatic dt, the same walls) until the unbalanced force
//       ratio is below 1e-3, then given random velocities of up to V0 m/s per component (and
//       spins up to V0 / r). ALPHA = 0.7: damped_leapfrog (PFC local damping); ALPHA = 0:
//       undamped_leapfrog. WALL_KN: stiffness of the four rigid walls (3e10 N/m is the default).
//       A run is "bounded" when the watchdog does not fire in STEPS steps and the kinetic energy
//       (sampled every 10 steps) never exceeds the initial total energy E0 (kinetic + elastic in
//       disc contacts and walls): walls are fixed, so no work enters and a stable integration
//       cannot exceed E0 by more than its small energy error. It is also "quiet" when its peak
//       kinetic energy is at most twice that of a reference run at 0.25 dt_crit (E0 is mostly the
//       packing's prestress; a bounded run that is not quiet has released some of it). Scan of
//       fractions 0.25-3, then, for each criterion, bisection to 0.005 between the largest
//       passing fraction below the first failing one and that one.
//   stability precision float|double STEPS [STRIDE=10]
//       The quiet lattice of tests/engine/stability_test.cpp (16 x 16 periodic hexagonal discs,
//       r0 3.5 mm, spacing 1 % below 2 r0 so pairs overlap by about 2 % of r0, radii +-0.2 %,
//       positions +-0.1 %; undamped, frictionless, six contacts per disc) run for STEPS steps at
//       dt = 0.8 dt_crit (of the double packing; the same dt in both precisions). Energy (in
//       double, from the scene's state) every STRIDE steps with the leapfrog invariant
//       E = sum 1/2 m v(n-1/2).v(n+1/2) + sum 1/2 Fn^2 / kn. Rows at n = 1e4, 1e5, 1e6 ... steps:
//       drift = |mean E over the last tenth of [0, n) - mean E over the first tenth|, and the
//       largest |E - E0| up to n, over E0 and (drift) over the peak kinetic energy; then a
//       separate timed run of STEPS steps without measurement (wall time).
//
// Columns: study,scalar,discs,alpha,wall_kn,dt_fraction,steps,outcome,ke_max_over_e0,ke_end_over_e0,
//          drift_over_e0,max_dev_over_e0,drift_over_ke_peak,wall_s,note
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "common/packing_scale.hpp"
#include "mhbs/mhbs.hpp"
#include "mhbs/specimen/layered_compaction.hpp"

namespace {

// ---------------------------------------------------------------------------------------------
// dt limit

template <class Integrator>
using walled_scene = mhbs::simulation<mhbs::scene_config<double, mhbs::contact::frictional_law, Integrator,
                                                         mhbs::neighbour::linked_cells_with_skin, mhbs::boundary::rigid_walls>>;

using mhbs_benchmarks::scale_for;
using mhbs_benchmarks::scaled;
using mhbs_benchmarks::static_touching;

mhbs::boundary::rigid_walls walls_of(const mhbs::packing& p, double kn) {
    return mhbs::boundary::rigid_walls::box(p.box_x0, p.box_y0, p.box_x1, p.box_y1, kn);
}

/// Elastic energy in the disc contacts (normal and shear springs of the linear law, forces of the
/// last step) and in the wall overlaps.
template <class Scene>
double elastic_energy(const Scene& sim) {
    const auto& law = sim.parameters().contact.particle;
    const auto& c = sim.contacts();
    double e = 0;
    for (std::size_t k = 0; k < c.size(); ++k)
        e += 0.5 * double(c.fn[k]) * c.fn[k] / law.kn + 0.5 * double(c.fs[k]) * c.fs[k] / law.ks;
    const auto& p = sim.particles();
    for (const auto& w : sim.boundary().walls)
        for (std::size_t q = 0; q < p.size(); ++q) {
            const auto cp = mhbs::boundary::detail::closest_on_segment(w, double(p.x[q]), double(p.y[q]));
            const double overlap = double(p.r[q]) - cp.distance;
            if (overlap > 0) e += 0.5 * w.kn * overlap * overlap;
        }
    return e;
}

struct dense_state {
    mhbs::packing discs;
    double scale = 1, touching = 0, settle_steps = 0, ratio = 0;
};

/// Generated, compressed to `touching`, settled with local damping between walls of stiffness wall_kn.
dense_state make_dense(std::size_t n, std::uint64_t seed, double touching, double wall_kn) {
    auto gs = mhbs::specimen::generation_settings::for_particles(n);
    gs.seed = seed;
    gs.threads = 1;
    const auto spec = mhbs::specimen::generate_specimen(gs);
    dense_state d;
    d.scale = scale_for(spec.discs, touching);
    d.discs = scaled(spec.discs, d.scale);
    using scene = walled_scene<mhbs::integrate::damped_leapfrog>;
    scene::settings s;
    s.threads = 1;
    scene sim(s, walls_of(d.discs, wall_kn), d.discs);
    long k = 0;
    for (; k < 100000; k += 500) {
        sim.run(500);
        if (sim.unbalanced_force_ratio() < 1e-3) break;
    }
    d.settle_steps = double(k + 500);
    d.ratio = sim.unbalanced_force_ratio();
    for (std::size_t q = 0; q < d.discs.size(); ++q) {
        d.discs.x[q] = sim.particles().x[q];
        d.discs.y[q] = sim.particles().y[q];
    }
    d.touching = static_touching(d.discs);
    return d;
}

struct trial {
    bool bounded = false, quiet = false;
    long steps = 0;
    double ke_max = 0, ke_end = 0, e0 = 0, ke0 = 0;
    std::string note;
};

template <class Integrator>
double dt_crit_of(const mhbs::packing& discs, double wall_kn) {
    typename walled_scene<Integrator>::settings s;
    s.threads = 1;
    return walled_scene<Integrator>(s, walls_of(discs, wall_kn), discs).critical().dt;
}

template <class Integrator>
trial run_trial(const mhbs::packing& discs, double wall_kn, double dt, long steps, double v0, std::uint64_t seed) {
    using scene = walled_scene<Integrator>;
    typename scene::settings s;
    s.threads = 1;
    s.time_step.mode = mhbs::time_step_mode::fixed_unguarded;
    s.time_step.dt = dt;
    scene sim(s, walls_of(discs, wall_kn), discs);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto& p = sim.particles();
    for (std::size_t q = 0; q < p.size(); ++q) {
        p.vx[q] = v0 * u(rng);
        p.vy[q] = v0 * u(rng);
        p.w[q] = v0 / p.r[q] * u(rng);
    }
    trial t;
    sim.step();  // forces of the initial positions (the first half-step kick is O(dt) small)
    t.ke0 = sim.kinetic_energy();
    t.e0 = t.ke0 + elastic_energy(sim);
    try {
        for (long k = 1; k < steps; ++k) {
            sim.step();
            if (k % 10 == 0) {
                const double ke = sim.kinetic_energy();
                t.ke_max = std::max(t.ke_max, ke);
                if (!(ke <= t.e0)) {
                    t.steps = k + 1;
                    t.ke_end = ke;
                    t.note = fmt::format("kinetic energy above E0 at step {}", k + 1);
                    return t;
                }
            }
        }
    } catch (const mhbs::simulation_error& e) {
        t.steps = sim.step_count();
        t.ke_end = sim.kinetic_energy();
        t.note = fmt::format("watchdog at step {}", e.step());
        return t;
    }
    t.steps = steps;
    t.ke_end = sim.kinetic_energy();
    t.bounded = true;
    return t;
}

template <class Integrator>
int dt_limit(std::size_t n, std::uint64_t seed, double alpha, double wall_kn, long steps, double touching, double v0) {
    const auto t0 = std::chrono::steady_clock::now();
    const dense_state d = make_dense(n, seed, touching, wall_kn);
    const double dt_crit = dt_crit_of<Integrator>(d.discs, wall_kn);
    {
        typename walled_scene<Integrator>::settings s;
        s.threads = 1;
        const walled_scene<Integrator> probe(s, walls_of(d.discs, wall_kn), d.discs);
        fmt::print(stderr, "stability: {} discs, scale {:.6f}, static touching {:.3f} after {} settle steps (ratio {:.2g}); "
                   "alpha {}, wall kn {:.3g}: {}\n", d.discs.size(), d.scale, d.touching, d.settle_steps, d.ratio, alpha,
                   wall_kn, probe.critical().describe());
    }
    std::map<double, trial> done;
    double ke_ref = -1;  // peak kinetic energy of the reference run at 0.25 dt_crit
    auto test = [&](double f) -> const trial& {
        auto it = done.find(f);
        if (it != done.end()) return it->second;
        trial t = run_trial<Integrator>(d.discs, wall_kn, f * dt_crit, steps, v0, seed + 100);
        if (ke_ref < 0) ke_ref = t.ke_max;
        t.quiet = t.bounded && t.ke_max <= 2.0 * ke_ref;
        const std::string outcome = t.quiet ? "quiet" : t.bounded ? "bounded" : "unbounded";
        fmt::print("dt_limit,double,{},{},{:.4g},{:.4f},{},{},{:.4g},{:.4g},,,,,KE0/E0 {:.3g}; peak KE / reference peak {:.3g}{}{}\n",
                   d.discs.size(), alpha, wall_kn, f, t.steps, outcome, t.ke_max / t.e0, t.ke_end / t.e0, t.ke0 / t.e0,
                   t.ke_max / ke_ref, t.note.empty() ? "" : "; ", t.note);
        std::fflush(stdout);
        return done.emplace(f, t).first->second;
    };
    test(0.25);  // the reference of the quiet criterion
    const std::vector<double> scan = {0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 3.0};
    for (double f : scan) test(f);
    // For each criterion: bisect between the largest passing scan fraction below the first failing
    // one and that one.
    auto limit = [&](auto&& pass, const std::string& name) {
        double lo = 0, hi = 0;
        bool monotone = true, failed = false;
        for (double f : scan) {
            const bool ok = pass(test(f));
            if (ok && failed) monotone = false;
            if (!ok && !failed) {
                failed = true;
                hi = f;
            }
            if (ok && !failed) lo = f;
        }
        if (hi == 0) hi = scan.back();
        while (hi - lo > 0.005) {
            const double mid = 0.5 * (lo + hi);
            if (pass(test(mid))) lo = mid;
            else hi = mid;
        }
        const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        fmt::print("dt_limit_result,double,{},{},{:.4g},{:.4f},{},largest_{},,,,,,{:.1f},first failing {:.4f}; dt_crit {:.5g} s; "
                   "touching {:.3f}; scan {}\n",
                   d.discs.size(), alpha, wall_kn, lo, steps, name, sec, hi, dt_crit, d.touching,
                   monotone ? "monotone" : "NOT monotone (a passing fraction above a failing one)");
    };
    limit([](const trial& t) { return t.bounded; }, "bounded");
    limit([](const trial& t) { return t.quiet; }, "quiet");
    return 0;
}

// ---------------------------------------------------------------------------------------------
// float against double

template <class S>
using quiet_scene = mhbs::simulation<mhbs::scene_config<S, mhbs::contact::frictional_law, mhbs::integrate::undamped_leapfrog,
                                                        mhbs::neighbour::linked_cells_with_skin, mhbs::boundary::periodic_box>>;

struct lattice {
    mhbs::packing discs;
    double lx, ly;
};

/// The packing of tests/engine/stability_test.cpp (quiet_lattice), same seed.
lattice quiet_lattice() {
    const int nx = 16, ny = 16;
    const double r0 = 3.5e-3, a = 2 * r0 * (1 - 0.01);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    lattice l;
    l.lx = nx * a;
    l.ly = ny * a * std::sqrt(3.0) / 2;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            l.discs.add((i + 0.5 * (j % 2)) * a + 1e-3 * r0 * u(rng), j * a * std::sqrt(3.0) / 2 + 1e-3 * r0 * u(rng),
                        r0 * (1 + 2e-3 * u(rng)));
    return l;
}

template <class S>
int precision(const std::string& name, long steps, long stride) {
    const auto l = quiet_lattice();
    const mhbs::boundary::periodic_box box(0, 0, l.lx, l.ly);
    typename quiet_scene<double>::settings sd;
    sd.contact.particle.mu = 0.0;
    sd.threads = 1;
    const double dt = 0.8 * quiet_scene<double>(sd, box, l.discs).critical().dt;
    typename quiet_scene<S>::settings s;
    s.contact.particle.mu = 0.0;
    s.threads = 1;
    s.time_step.mode = mhbs::time_step_mode::fixed;
    s.time_step.dt = dt;
    const double kn = s.contact.particle.kn;
    std::vector<long> marks;
    for (long m = 10000; m <= steps; m *= 10) marks.push_back(m);
    {
        quiet_scene<S> sim(s, box, l.discs);
        auto& p = sim.particles();
        const std::size_t n = p.size();
        std::vector<double> vx(n), vy(n);
        double e0 = 0, ke_peak = 0, max_dev = 0;
        // Per mark m: mean energy over the first and the last tenth of [0, m).
        std::vector<double> first(marks.size(), 0.0), last(marks.size(), 0.0);
        std::vector<long> n_first(marks.size(), 0), n_last(marks.size(), 0);
        std::size_t touching0 = 0;
        bool contacts_constant = true;
        std::size_t next_mark = 0;
        for (long k = 0; k < steps; ++k) {
            const bool sample = k % stride == 0;
            if (sample)
                for (std::size_t q = 0; q < n; ++q) {
                    vx[q] = double(p.vx[q]);
                    vy[q] = double(p.vy[q]);
                }
            sim.step();
            if (sample) {
                double ke = 0, pe = 0;
                std::size_t touching = 0;
                for (std::size_t q = 0; q < n; ++q) ke += 0.5 * p.mass(q) * (vx[q] * double(p.vx[q]) + vy[q] * double(p.vy[q]));
                const auto& c = sim.contacts();
                for (std::size_t q = 0; q < c.size(); ++q) {
                    pe += 0.5 * double(c.fn[q]) * double(c.fn[q]) / kn;
                    touching += c.fn[q] > 0;
                }
                const double e = ke + pe;
                if (k == 0) {
                    e0 = e;
                    touching0 = touching;
                }
                contacts_constant = contacts_constant && touching == touching0;
                ke_peak = std::max(ke_peak, ke);
                max_dev = std::max(max_dev, std::abs(e - e0));
                for (std::size_t m = next_mark; m < marks.size(); ++m) {
                    if (k < marks[m] / 10) {
                        first[m] += e;
                        ++n_first[m];
                    }
                    if (k >= marks[m] - marks[m] / 10 && k < marks[m]) {
                        last[m] += e;
                        ++n_last[m];
                    }
                }
            }
            if (next_mark < marks.size() && k + 1 == marks[next_mark]) {
                const std::size_t m = next_mark;
                const double drift = std::abs(last[m] / double(n_last[m]) - first[m] / double(n_first[m]));
                fmt::print("precision,{},{},0,0,0.8,{},{},,,{:.3e},{:.3e},{:.3e},,E0 {:.6g} J; peak kinetic {:.4g} J; dt {:.5g} s; "
                           "{} touching rows{}\n",
                           name, n, k + 1,
                           !std::isfinite(max_dev) ? "unbounded"
                           : contacts_constant     ? "bounded"
                                                   : "bounded (contact set changed)",
                           drift / e0,
                           max_dev / e0, drift / ke_peak, e0, ke_peak, dt, touching0,
                           contacts_constant ? "; constant" : "");
                ++next_mark;
            }
        }
    }
    {
        quiet_scene<S> sim(s, box, l.discs);
        const auto t0 = std::chrono::steady_clock::now();
        sim.run(steps);
        const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        fmt::print("precision_time,{},{},0,0,0.8,{},timed,,,,,,{:.3f},{:.4g} particle-steps/s; 1 thread\n", name,
                   sim.particles().size(), steps, sec, double(sim.particles().size()) * double(steps) / sec);
    }
    return 0;
}

int usage(const char* self) {
    fmt::print(stderr,
               "usage: {0} dtlimit N SEED ALPHA(0.7|0) WALL_KN [STEPS=20000] [TOUCHING=3.5] [V0=0.01]\n"
               "       {0} precision float|double STEPS [STRIDE=10]\n",
               self);
    return 2;
}

}  // namespace

int main(int argc, char** argv) try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "dtlimit" && argc >= 6) {
        const auto n = std::size_t(std::atol(argv[2]));
        const auto seed = std::uint64_t(std::atoll(argv[3]));
        const double alpha = std::atof(argv[4]), wall_kn = std::atof(argv[5]);
        const long steps = argc > 6 ? std::atol(argv[6]) : 20000;
        const double touching = argc > 7 ? std::atof(argv[7]) : 3.5;
        const double v0 = argc > 8 ? std::atof(argv[8]) : 0.01;
        if (alpha == 0.7) return dt_limit<mhbs::integrate::damped_leapfrog>(n, seed, alpha, wall_kn, steps, touching, v0);
        if (alpha == 0.0) return dt_limit<mhbs::integrate::undamped_leapfrog>(n, seed, alpha, wall_kn, steps, touching, v0);
        fmt::print(stderr, "stability: ALPHA must be 0.7 (the damped_leapfrog default) or 0\n");
        return 2;
    }
    if (mode == "precision" && argc >= 4) {
        const std::string scalar = argv[2];
        const long steps = std::atol(argv[3]);
        const long stride = argc > 4 ? std::atol(argv[4]) : 10;
        if (scalar == "float") return precision<float>(scalar, steps, stride);
        if (scalar == "double") return precision<double>(scalar, steps, stride);
    }
    return usage(argv[0]);
} catch (const std::exception& e) {
    fmt::print(stderr, "stability: {}\n", e.what());
    return 1;
}
