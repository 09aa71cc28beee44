// Must not compile: a neighbour search without a skin or candidates() is rejected by
// simulation<>'s static_assert, "mhbs: Config::neighbour does not satisfy mhbs::neighbour::NeighbourSearch".
#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

struct not_a_search {
    struct parameters {
        void validate() const {}
    };
};

using bad = mhbs::simulation<mhbs::scene_config<double, mhbs::contact::frictional_law,
                                                mhbs::integrate::damped_leapfrog, not_a_search>>;

int main() { return sizeof(bad) > 0 ? 0 : 1; }
