// Must not compile: an integrator without step() is rejected by simulation<>'s static_assert,
// "mhbs: Config::integrator does not satisfy mhbs::integrate::Integrator".
#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

struct not_an_integrator {
    struct parameters {
        void validate() const {}
    };
};

using bad = mhbs::simulation<mhbs::scene_config<double, mhbs::contact::frictional_law, not_an_integrator>>;

int main() { return sizeof(bad) > 0 ? 0 : 1; }
