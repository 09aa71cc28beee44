// How a contact-law part declares its history (after a LAMMPS granular sub-model's history size):
// each column has a name and a type. The engine stores every column as a structure-of-arrays slice
// of the scene's scalar, so the branch-free force loop reads one element type and vectorises; a
// `code` column holds an enum's small integer value, exact in float and double, and is read back
// through code_of<E>() outside the kernel.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace mhbs::contact {

enum class column_type : std::uint8_t {
    real,  // a physical quantity (force, moment, stiffness, length)
    code,  // an enum value
};

struct history_column {
    std::string_view name;
    column_type type = column_type::real;
};

/// The enum stored in a `code` column.
template <class E, class S>
[[nodiscard]] constexpr E code_of(S stored) noexcept {
    return static_cast<E>(static_cast<int>(stored));
}

/// The stored value of an enum in a `code` column.
template <class S, class E>
[[nodiscard]] constexpr S code_value(E e) noexcept {
    return S(static_cast<int>(e));
}

/// The columns of several parts laid end to end, in slot order.
template <std::size_t... N>
constexpr auto concat_columns(const std::array<history_column, N>&... parts) {
    std::array<history_column, (N + ... + 0)> all{};
    std::size_t k = 0;
    ((void)[&] {
        for (const auto& c : parts) all[k++] = c;
    }(), ...);
    return all;
}

}  // namespace mhbs::contact
