// Must not compile: a contact law without evaluate() is rejected by simulation<>'s static_assert,
// "mhbs: Config::contact_law does not satisfy mhbs::contact::ContactLaw".
#include <cstddef>

#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

struct not_a_law {
    static constexpr std::size_t history_size = 1;
    static constexpr bool has_rolling = false, has_bond = false;
    struct parameters {
        void validate() const {}
    };
};

using bad = mhbs::simulation<mhbs::scene_config<double, not_a_law>>;

int main() { return sizeof(bad) > 0 ? 0 : 1; }
