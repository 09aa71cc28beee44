// Must not compile: a complete contact law except for stiffness() (which the time-step guard
// calls). simulation<>'s static_assert names the concept, and the compiler's note names the
// missing expression L::stiffness(...).
#define MHBS_LEAVE_OUT_STIFFNESS
#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"
#include "wrapped_law.hpp"

using bad = mhbs::simulation<mhbs::scene_config<double, wrapped_law>>;

int main() { return sizeof(bad) > 0 ? 0 : 1; }
