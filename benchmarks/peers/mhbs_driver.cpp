// mhbs side of the side-by-side peer run (benchmarks/peers/lammps_side_by_side.sh).
//
// Reads a packing file, builds one of the named scenes between rigid walls on the packing's box,
// runs `warmup` steps, then times `steps` steps of simulation::step() with a steady clock, and
// prints one CSV line:
//   code,scene,threads,discs,steps,seconds,particle_steps_per_s,dt,rebuilds,rows,touching,bonds
//
//   mhbs_driver dt PACKING                    prints 0.8 dt_crit of the frictional scene (s)
//   mhbs_driver run PACKING SCENE STEPS THREADS DT [WARMUP=50]
//     SCENE: frictional | rolling | bonded     DT: fixed step (s), 0 = automatic (0.8 dt_crit)
//
// The bonded scene is mh_bonded_scene with hydrate bonds at 274 K / 10 MPa (signed phase policy)
// formed on every pair with a gap below l_cr (touching pairs included) before the warm-up.
//
// Not a Google Benchmark program: the script compiles it directly with g++.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <fmt/format.h>

#include "mhbs/mhbs.hpp"

namespace {

template <class Scene>
int run_scene(const std::string& name, const mhbs::packing& discs, long steps, int threads, double dt, long warmup) {
    typename Scene::settings s;
    s.threads = threads;
    if (dt > 0) {
        s.time_step.mode = mhbs::time_step_mode::fixed;
        s.time_step.dt = dt;
    }
    std::size_t bonds = 0;
    if constexpr (Scene::contact_law::has_bond)
        s.contact.bond = mhbs::contact::hydrate_bond::parameters::from(
            mhbs::hydrate_properties<mhbs::signed_phase>(274.0, 10.0e6));
    Scene sim(s, mhbs::boundary::rigid_walls::box(discs.box_x0, discs.box_y0, discs.box_x1, discs.box_y1), discs);
    if constexpr (Scene::contact_law::has_bond) bonds = sim.form_bonds();
    sim.run(warmup);
    const auto rebuilds0 = sim.rebuild_count();
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t cpu0 = std::clock();
    sim.run(steps);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // CPU time as well: on a shared machine it leaves out the time the run waited for a core.
    const double cpu_seconds = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
    std::size_t touching = 0;
    for (std::size_t c = 0; c < sim.contacts().size(); ++c) touching += sim.contacts().fn[c] != 0;
    if constexpr (Scene::contact_law::has_bond) bonds = sim.intact_bonds();
    fmt::print("mhbs,{},{},{},{},{:.4f},{:.6g},{:.6g},{},{},{},{},{:.4f}\n", name, threads, discs.size(), steps, seconds,
               double(discs.size()) * double(steps) / seconds, sim.dt(), sim.rebuild_count() - rebuilds0,
               sim.contacts().size(), touching, bonds, cpu_seconds);
    return 0;
}

}  // namespace

int main(int argc, char** argv) try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "dt" && argc == 3) {
        const auto discs = mhbs::io::read_packing(argv[2]);
        mhbs::frictional_scene<double>::settings s;
        s.threads = 1;
        mhbs::frictional_scene<double> sim(
            s, mhbs::boundary::rigid_walls::box(discs.box_x0, discs.box_y0, discs.box_x1, discs.box_y1), discs);
        fmt::print("{:.6g}\n", sim.dt());
        return 0;
    }
    if (mode == "run" && argc >= 7) {
        const auto discs = mhbs::io::read_packing(argv[2]);
        const std::string scene = argv[3];
        const long steps = std::atol(argv[4]);
        const int threads = std::atoi(argv[5]);
        const double dt = std::atof(argv[6]);
        const long warmup = argc > 7 ? std::atol(argv[7]) : 50;
        if (scene == "frictional") return run_scene<mhbs::frictional_scene<double>>(scene, discs, steps, threads, dt, warmup);
        if (scene == "rolling") return run_scene<mhbs::rolling_scene<double>>(scene, discs, steps, threads, dt, warmup);
        if (scene == "bonded") return run_scene<mhbs::mh_bonded_scene<double>>(scene, discs, steps, threads, dt, warmup);
        fmt::print(stderr, "unknown scene '{}'\n", scene);
        return 2;
    }
    fmt::print(stderr, "usage: {0} dt PACKING\n       {0} run PACKING frictional|rolling|bonded STEPS THREADS DT [WARMUP]\n",
               argv[0]);
    return 2;
} catch (const std::exception& e) {
    fmt::print(stderr, "mhbs_driver: {}\n", e.what());
    return 1;
}
