// Control for the compile-fail tests: the same harness with valid policies compiles, so a
// failure of the bad_* targets comes from the policy, not from the set-up. The law written
// outside mhbs satisfies ContactLaw, and so it compiles in the engine: constructing and stepping
// the simulation instantiates every member the engine calls.
#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"
#include "wrapped_law.hpp"

using good = mhbs::simulation<mhbs::scene_config<double, mhbs::contact::frictional_law>>;
using own = mhbs::simulation<mhbs::scene_config<double, wrapped_law>>;

int main(int argc, char**) {
    if (argc > 1000) {  // never runs: the point is that it compiles
        mhbs::packing discs;
        own sim({}, mhbs::boundary::rigid_walls::box(0, 0, 1, 1), discs);
        sim.run(1);
        return int(sim.step_count());
    }
    return sizeof(good) > 0 && sizeof(own) > 0 ? 0 : 1;
}
