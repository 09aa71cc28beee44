// The slots of a contact law, as concepts (after LAMMPS GRANULAR's sub-model slots, made
// compile-time). A policy states what it needs as static constexpr members; the composer lays out
// exactly that many history columns, so an empty slot costs no storage and no code.
#pragma once

#include <concepts>
#include <cstddef>

#include "mhbs/contact/kinematics.hpp"

namespace mhbs::contact {

template <class P>
concept ParticlePart = requires(const typename P::parameters& p, const contact_kinematics<double>& k,
                                double& fs) {
    { P::history_size } -> std::convertible_to<std::size_t>;
    { p.validate() };
    { p.kn } -> std::convertible_to<double>;
    { p.ks } -> std::convertible_to<double>;
    { P::apply(p, k, fs).fn } -> std::convertible_to<double>;
    { P::apply(p, k, fs).fs } -> std::convertible_to<double>;
};

template <class R>
concept RollingPart = requires(const typename R::parameters& p) {
    { R::enabled } -> std::convertible_to<bool>;
    { R::history_size } -> std::convertible_to<std::size_t>;
    { p.validate() };
} && (!R::enabled || requires(const typename R::parameters& p, const contact_kinematics<double>& k, double& m) {
    { R::apply(p, k, 1.0, 1.0, m) } -> std::convertible_to<double>;
    { R::stiffness(p, 1.0, 1.0) } -> std::convertible_to<double>;
});

template <class B>
concept BondPart = requires(const typename B::parameters& p) {
    { B::enabled } -> std::convertible_to<bool>;
    { B::history_size } -> std::convertible_to<std::size_t>;
    { p.validate() };
} && (!B::enabled || requires(const typename B::parameters& p, const contact_kinematics<double>& k,
                               double* const* h, const double* const* ch) {
    { B::apply(p, k, h, std::size_t{}).fn } -> std::convertible_to<double>;
    { B::keeps_alive(ch, std::size_t{}) } -> std::convertible_to<bool>;
});

/// What the simulation needs of a composed contact law.
template <class L>
concept ContactLaw = requires(const typename L::parameters& p, const contact_kinematics<double>& k,
                              double* const* h, std::size_t c) {
    { L::history_size } -> std::convertible_to<std::size_t>;
    { L::has_rolling } -> std::convertible_to<bool>;
    { L::has_bond } -> std::convertible_to<bool>;
    { p.validate() };
    { L::evaluate(p, k, h, c).fn } -> std::convertible_to<double>;
};

}  // namespace mhbs::contact
