// Control for the compile-fail tests: the same harness with valid policies compiles, so a
// failure of the bad_* targets comes from the policy, not from the set-up.
#include "mhbs/mhbs.hpp"

using good = mhbs::simulation<mhbs::scene_config<double, mhbs::contact::frictional_law>>;

int main() { return sizeof(good) > 0 ? 0 : 1; }
