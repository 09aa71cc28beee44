// Writes the spec's 24,000-disc packing (multi-layer compaction between rigid walls, spec
// section 8) to a plain-text packing file, for the side-by-side peer run.
//
// Not a Google Benchmark program (it lives under peers/, which the benchmarks glob skips); the
// peer script compiles it directly:
//   g++ -O2 -std=c++20 -fopenmp -I include benchmarks/peers/make_packing.cpp -lfmt -o make_packing
//   ./make_packing out.txt [particles=24000] [seed=1] [settle_steps=0] [pressure_pa=0]
//   ./make_packing --press in.txt out.txt pressure_pa      (press an existing packing)
//
// settle_steps > 0: after generation, run the frictional scene (mu 0.5, local damping 0.7, walls
// fixed on the packing's box, automatic dt, no density scaling) for up to that many steps, or until
// the unbalanced force ratio drops below 1e-3, and write the settled positions. The generator's
// last layers can be left far from equilibrium (overlaps near 1 mm under the lid for 24,000 discs,
// seed 2), which an undamped peer code cannot start from.
//
// pressure_pa > 0: then press the four walls in, each servo-controlled to that stress, until every
// wall is within 2 % of it and the unbalanced force ratio is below 1e-3, and write the packing with
// the walls' final box. A settled packing has about one touching contact per disc; a specimen
// consolidated to 1 MPa, what the biaxial test shears, has about three.
#include <chrono>
#include <cstdio>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include <fmt/format.h>

#include "mhbs/io/packing_file.hpp"
#include "mhbs/specimen/layered_compaction.hpp"

namespace {

/// Walls in order bottom, right, top, left (rigid_walls::box); each moves inward at a speed
/// proportional to its stress deficit, capped at 0.2 m/s (about 2.5e-7 m per step, below the
/// 1.3e-5 m overlap that carries 1 MPa on a 7.5 mm disc). The loose packing creeps as it densifies:
/// at 0.05 m/s it sat at 86 % of 1 MPa for 500,000 steps.
template <class Scene>
void press(Scene& sim, mhbs::packing& out, double pressure) {
    auto& w = sim.boundary().walls;
    const double v_max = 0.2;
    const double inward[4][2] = {{0, 1}, {-1, 0}, {0, -1}, {1, 0}};
    for (long k = 0; k < 2000000; k += 100) {
        const double width = w[1].x0 - w[3].x0, height = w[2].y0 - w[0].y0;
        double worst = 0;
        for (int q = 0; q < 4; ++q) {
            const double load = q % 2 == 0 ? std::abs(w[q].load_y) : std::abs(w[q].load_x);
            const double stress = load / (q % 2 == 0 ? width : height);
            const double deficit = std::clamp((pressure - stress) / pressure, -1.0, 1.0);
            worst = std::max(worst, std::abs(deficit));
            w[q].vx = v_max * deficit * inward[q][0];
            w[q].vy = v_max * deficit * inward[q][1];
        }
        const double ratio = sim.unbalanced_force_ratio();
        if (k % 20000 == 0)
            fmt::print(stderr, "  press step {}: worst wall stress error {:.3g}, unbalanced ratio {:.3g}, box {:.4f} x {:.4f} m\n",
                       k, worst, ratio, width, height);
        if (worst < 0.02 && ratio < 1e-3) break;
        sim.run(100);
    }
    for (auto& wall : w) wall.vx = wall.vy = 0;
    out.box_x0 = w[3].x0;
    out.box_x1 = w[1].x0;
    out.box_y0 = w[0].y0;
    out.box_y1 = w[2].y0;
    std::size_t touching = 0;
    for (std::size_t c = 0; c < sim.contacts().size(); ++c) touching += sim.contacts().fn[c] > 0;
    fmt::print(stderr, "  pressed to {:.4g} Pa: touching contacts per disc {:.3f}\n", pressure,
               2.0 * double(touching) / double(out.size()));
}

}  // namespace

int press_file(const char* in, const char* out_path, double pressure) {
    mhbs::packing out = mhbs::io::read_packing(in);
    using scene = mhbs::frictional_scene<double>;
    scene::settings ss;
    scene sim(ss, mhbs::boundary::rigid_walls::box(out.box_x0, out.box_y0, out.box_x1, out.box_y1), out);
    press(sim, out, pressure);
    for (std::size_t q = 0; q < out.size(); ++q) {
        out.x[q] = sim.particles().x[q];
        out.y[q] = sim.particles().y[q];
    }
    mhbs::io::write_packing(out_path, out);
    fmt::print("wrote {} discs to {}: box {:.4f} x {:.4f} m\n", out.size(), out_path, out.box_x1 - out.box_x0,
               out.box_y1 - out.box_y0);
    return 0;
}

int main(int argc, char** argv) {
    if (argc == 5 && std::string(argv[1]) == "--press") return press_file(argv[2], argv[3], std::atof(argv[4]));
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s out.txt [particles=24000] [seed=1]\n", argv[0]);
        return 2;
    }
    const std::size_t n = argc > 2 ? std::size_t(std::atol(argv[2])) : 24000;
    auto settings = mhbs::specimen::generation_settings::for_particles(n);
    if (argc > 3) settings.seed = std::uint64_t(std::atoll(argv[3]));
    const auto t0 = std::chrono::steady_clock::now();
    const auto spec = mhbs::specimen::generate_specimen(
        settings,
        [](int layer, int layers, std::int64_t steps) { fmt::print(stderr, "  layer {}/{} ({} steps)\n", layer, layers, steps); });
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    mhbs::packing out = spec.discs;
    const long settle = argc > 4 ? std::atol(argv[4]) : 0;
    if (settle > 0) {
        using scene = mhbs::frictional_scene<double>;
        scene::settings ss;
        scene sim(ss, mhbs::boundary::rigid_walls::box(out.box_x0, out.box_y0, out.box_x1, out.box_y1), out);
        long k = 0;
        for (; k < settle; k += 250) {
            sim.run(250);
            const double ratio = sim.unbalanced_force_ratio();
            std::size_t touching = 0;
            double worst = 0;
            for (std::size_t c = 0; c < sim.contacts().size(); ++c) touching += sim.contacts().fn[c] > 0;
            for (std::size_t c = 0; c < sim.contacts().size(); ++c)
                worst = std::max(worst, double(sim.contacts().fn[c]) / 6.0e8);
            fmt::print(stderr, "  settle step {}: unbalanced ratio {:.3g}, touching/disc {:.3f}, max overlap {:.3g} m, KE {:.3g} J\n",
                       k + 250, ratio, 2.0 * double(touching) / double(out.size()), worst, sim.kinetic_energy());
            if (ratio < 1e-3) break;
        }
        const double pressure = argc > 5 ? std::atof(argv[5]) : 0.0;
        if (pressure > 0) press(sim, out, pressure);
        for (std::size_t q = 0; q < out.size(); ++q) {
            out.x[q] = sim.particles().x[q];
            out.y[q] = sim.particles().y[q];
        }
    }
    mhbs::io::write_packing(argv[1], out);
    // The box written (pressed walls when a pressure was given); void ratio and overlap are the generator's.
    fmt::print("wrote {} discs to {} ({:.1f} s to generate): box {:.4f} x {:.4f} m; generated void ratio {:.4f}, "
               "max overlap {:.3g} r_mean\n",
               out.size(), argv[1], s, out.box_x1 - out.box_x0, out.box_y1 - out.box_y0, spec.void_ratio, spec.max_overlap);
    return 0;
}
