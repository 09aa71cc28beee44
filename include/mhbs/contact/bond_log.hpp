// Cold record of bond failures: which pair broke, how, when. The hydrate bond's failure-log
// policy: filled after the force loop, in contact order (deterministic), from the blocks with a failure.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mhbs/contact/bond_state.hpp"

namespace mhbs::contact {

struct bond_event {
    std::uint32_t i, j;
    bond_failure mode;
    std::int64_t step;
    double time;
    double tag;  // the protocol's progress variable at failure (the biaxial test sets eps_a)
};

struct bond_log {
    std::size_t formed = 0;
    std::array<std::int64_t, 5> broken{};  // by bond_failure value; [0] unused
    std::vector<bond_event> events;
    double tag = 0;  // copied into each event

    [[nodiscard]] std::int64_t broken_total() const noexcept {
        return broken[1] + broken[2] + broken[3] + broken[4];
    }

    template <class Ar>
    void serialize(Ar& ar) {
        ar(formed)(broken)(events)(tag);
    }

    void record(std::uint32_t i, std::uint32_t j, bond_failure mode, std::int64_t step, double time) {
        ++broken[std::size_t(mode)];
        events.push_back({i, j, mode, step, time, tag});
    }
};

}  // namespace mhbs::contact
