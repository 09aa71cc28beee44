// Writes the spec's 24,000-disc packing (multi-layer compaction between rigid walls, spec
// section 8) to a plain-text packing file, for the side-by-side peer run.
//
// Not a Google Benchmark program (it lives under peers/, which the benchmarks glob skips); the
// peer script compiles it directly:
//   g++ -O2 -std=c++20 -fopenmp -I include benchmarks/peers/make_packing.cpp -lfmt -o make_packing
//   ./make_packing out.txt [particles=24000] [seed=1] [settle_steps=0]
//
// settle_steps > 0: after generation, run the frictional scene (mu 0.5, local damping 0.7, walls
// fixed on the packing's box, automatic dt, no density scaling) for up to that many steps, or until
// the unbalanced force ratio drops below 1e-3, and write the settled positions. The generator's
// last layers can be left far from equilibrium (overlaps near 1 mm under the lid for 24,000 discs,
// seed 2), which an undamped peer code cannot start from.
#include <chrono>
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <string>

#include <fmt/format.h>

#include "mhbs/io/packing_file.hpp"
#include "mhbs/specimen/layered_compaction.hpp"

int main(int argc, char** argv) {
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
        for (std::size_t q = 0; q < out.size(); ++q) {
            out.x[q] = sim.particles().x[q];
            out.y[q] = sim.particles().y[q];
        }
    }
    mhbs::io::write_packing(argv[1], out);
    fmt::print("wrote {} discs to {} in {:.1f} s: box {:.4f} x {:.4f} m, void ratio {:.4f}, max overlap {:.3g} r_mean\n",
               spec.discs.size(), argv[1], s, spec.discs.box_x1 - spec.discs.box_x0,
               spec.discs.box_y1 - spec.discs.box_y0, spec.void_ratio, spec.max_overlap);
    return 0;
}
