// What the measurements need from a simulation, as concepts: the contact columns they read and
// the branch-vector rule of the space (minimum image in a periodic box).
//
// Measurements are free functions called on demand: nothing here is touched by the time loop, so
// a measurement nobody asks for costs nothing.
#pragma once

#include <concepts>
#include <cstddef>

namespace mhbs::measure {

/// Contact records as mhbs::contact_store lays them out: pair columns i < j and the results of the
/// last force evaluation. fx, fy: world-frame force ON disc i (j receives the opposite); fn, fs:
/// contact-frame normal (compression > 0) and shear force (spec section 1).
template <class C>
concept ContactRecords = requires(const C& c, std::size_t k) {
    { c.size() } -> std::convertible_to<std::size_t>;
    { c.i[k] } -> std::convertible_to<std::size_t>;
    { c.j[k] } -> std::convertible_to<std::size_t>;
    { c.fx[k] } -> std::convertible_to<double>;
    { c.fy[k] } -> std::convertible_to<double>;
    { c.fn[k] } -> std::convertible_to<double>;
    { c.fs[k] } -> std::convertible_to<double>;
};

/// Open space: the branch vector is the plain difference of centres. Any boundary with a
/// `minimum_image(dx, dy)` member (mhbs::boundary::periodic_box) can be passed instead.
struct open_space {
    template <class S>
    void minimum_image(S&, S&) const noexcept {}
};

template <class Space, class S>
concept BranchRule = requires(const Space& s, S& dx, S& dy) { s.minimum_image(dx, dy); };

/// A contact carries force when its last evaluation gave a non-zero normal or shear force
/// (touching pairs, and bonded pairs across a gap; candidate rows out of reach carry none).
template <ContactRecords C>
[[nodiscard]] inline bool carries_force(const C& c, std::size_t k) noexcept {
    return double(c.fn[k]) != 0.0 || double(c.fs[k]) != 0.0;
}

}  // namespace mhbs::measure
