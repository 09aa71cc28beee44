// The boundary slot: what the simulation asks of walls, a periodic box or a membrane.
#pragma once

#include <concepts>
#include <string>
#include <vector>

#include "mhbs/boundary/domain.hpp"
#include "mhbs/core/particle_store.hpp"

namespace mhbs::boundary {

template <class B>
concept Boundary = requires(B b, const B& cb, particle_store<double>& p, const particle_store<double>& cp,
                            double& dx, std::vector<double>& k) {
    { B::periodic_x } -> std::convertible_to<bool>;
    { B::periodic_y } -> std::convertible_to<bool>;
    { cb.validate() };
    { cb.minimum_image(dx, dx) };
    { cb.search_domain(cp) } -> std::same_as<domain>;
    { b.rebuild(cp, 0.0) };
    { b.apply(p) };
    { cb.add_stiffness(cp, k, k, k) };
    { b.advance(p, 0.0) };
    { cb.displacement_since_rebuild() } -> std::convertible_to<double>;
};

/// What the biaxial protocol needs of a specimen's boundary on top of Boundary: two platens
/// (the top one velocity-controlled, each reporting its load and width) and two side boundaries
/// holding sigma_3 (reporting their lateral load and outline). Rigid servo walls and flexible
/// membranes are its two models.
template <class B>
concept BiaxialBoundary = Boundary<B> && requires(B b, const B& cb, int side, bool top) {
    { cb.height() } -> std::convertible_to<double>;
    { cb.mean_width() } -> std::convertible_to<double>;
    { cb.specimen_area() } -> std::convertible_to<double>;
    { cb.top() } -> std::convertible_to<double>;
    { cb.bottom() } -> std::convertible_to<double>;
    { cb.top_load() } -> std::convertible_to<double>;
    { cb.bottom_load() } -> std::convertible_to<double>;
    { cb.platen_width(top) } -> std::convertible_to<double>;
    { cb.lateral_load(side) } -> std::convertible_to<double>;
    { cb.side_unbalance() } -> std::convertible_to<double>;
    { cb.side_outline(side) };
    { cb.top_velocity() } -> std::convertible_to<double>;
    { b.set_top_velocity(0.0) };
    { cb.settings().platen_stiffness } -> std::convertible_to<double>;
    { cb.describe() } -> std::convertible_to<std::string>;
};

}  // namespace mhbs::boundary
