// The slots of a contact law, as concepts (after LAMMPS GRANULAR's sub-model slots, made
// compile-time). A policy states what it needs as static constexpr members; the composer lays out
// exactly that many history columns, so an empty slot costs no storage and no code.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>

#include "mhbs/contact/kinematics.hpp"
#include "mhbs/contact/result.hpp"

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
    { B::columns.size() } -> std::convertible_to<std::size_t>;
    { p.validate() };
} && (!B::enabled || requires(const typename B::parameters& p, const contact_kinematics<double>& k,
                               double* const* h, const double* const* ch, typename B::failure_log& log,
                               const std::uint32_t* ij) {
    { B::apply(p, k, h, std::size_t{}).fn } -> std::convertible_to<double>;
    { B::keeps_alive(ch, std::size_t{}) } -> std::convertible_to<bool>;
    { B::stiffness(p, ch, std::size_t{}) } -> std::same_as<contact_stiffness>;
    { B::reach(p) } -> std::convertible_to<double>;
    { B::form(p, k, h, std::size_t{}) } -> std::convertible_to<bool>;
    { B::log_failures(log, h, ij, ij, std::size_t{}, std::size_t{}, std::int64_t{}, 0.0) };
    { B::count_failed(ch, std::size_t{}, std::size_t{}) } -> std::convertible_to<std::size_t>;
    { B::count_intact(ch, std::size_t{}) } -> std::convertible_to<std::size_t>;
    { B::view_of(ch, std::size_t{}) };
    { log.tag } -> std::convertible_to<double>;
});

/// Everything the simulation asks of a composed contact law: a law that satisfies this compiles in
/// the engine (tests/compile_fail shows the message for a law that lacks one function).
template <class L>
concept ContactLaw = requires(const typename L::parameters& p, const contact_kinematics<double>& k,
                              double* const* h, const double* const* ch, std::size_t c) {
    { L::history_size } -> std::convertible_to<std::size_t>;
    { L::has_rolling } -> std::convertible_to<bool>;
    { L::has_bond } -> std::convertible_to<bool>;
    { L::has_deferred_bond } -> std::convertible_to<bool>;
    typename L::failure_log;
    { p.validate() };
    { L::evaluate(p, k, h, c).fn } -> std::convertible_to<double>;
    { L::evaluate(p, k, h, c).fs } -> std::convertible_to<double>;
    { L::evaluate(p, k, h, c).m } -> std::convertible_to<double>;
    { L::stiffness(p, k, ch, c) } -> std::same_as<contact_stiffness>;
    { L::single_contact_stiffness(p, 1.0) } -> std::same_as<contact_stiffness>;
    { L::keeps_alive(ch, c) } -> std::convertible_to<bool>;
    { L::reach(p) } -> std::convertible_to<double>;
} && (!L::has_deferred_bond || requires(const typename L::parameters& p, const contact_kinematics<double>& k,
                                        double* const* h, std::size_t c) {
    { L::evaluate_deferred(p, k, h, c).fn } -> std::convertible_to<double>;
    { L::pending(h, c) } -> std::convertible_to<bool>;
    { L::resolve(p, k, h, c).fn } -> std::convertible_to<double>;
}) && (!L::has_bond || requires(const typename L::parameters& p, const contact_kinematics<double>& k,
                                double* const* h, const double* const* ch, typename L::failure_log& log,
                                const std::uint32_t* ij, std::size_t c) {
    { L::form(p, k, h, c) } -> std::convertible_to<bool>;
    { L::log_failures(log, h, ij, ij, c, c, std::int64_t{}, 0.0) };
    { L::count_failed(ch, c, c) } -> std::convertible_to<std::size_t>;
    { L::count_intact(ch, c) } -> std::convertible_to<std::size_t>;
    { L::bond_at(ch, c) };
    { log.tag } -> std::convertible_to<double>;
});

}  // namespace mhbs::contact
