// The empty bond slot: a scene without hydrate bonds has no bond columns and runs no bond code.
#pragma once

#include <array>
#include <cstddef>

#include "mhbs/contact/history_column.hpp"

namespace mhbs::contact {

struct no_bond {
    static constexpr bool enabled = false;
    static constexpr std::array<history_column, 0> columns{};
    static constexpr std::size_t history_size = 0;
    struct parameters {
        void validate() const {}
    };
};

}  // namespace mhbs::contact
