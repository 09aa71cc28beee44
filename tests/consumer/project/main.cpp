// Two discs meet head-on; the program exits 0 when the struck disc was set moving and the
// (locally damped) collision lost energy rather than made it, so a consumer build proves both that
// the headers compile and that they work.
#include <mhbs/mhbs.hpp>

int main() {
    mhbs::packing discs;
    discs.add(0.0, 0.0, 3e-3);
    discs.add(6.1e-3, 0.0, 3e-3);
    mhbs::frictional_scene<double> sim({}, {}, discs);
    sim.particles().vx[0] = 0.5;
    const double e0 = sim.kinetic_energy();
    sim.run(2000);
    return sim.particles().vx[1] > 0 && sim.kinetic_energy() < e0 ? 0 : 1;
}
