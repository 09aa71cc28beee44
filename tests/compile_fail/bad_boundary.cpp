// Must not compile: a type that is not a boundary is rejected by simulation<>'s static_assert,
// "mhbs: Config::boundary does not satisfy mhbs::boundary::Boundary".
#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

struct not_a_boundary {};

using bad = mhbs::simulation<mhbs::scene_config<double, mhbs::contact::frictional_law, mhbs::integrate::damped_leapfrog,
                                                mhbs::neighbour::linked_cells_with_skin, not_a_boundary>>;

int main() { return sizeof(bad) > 0 ? 0 : 1; }
