// Structure-of-arrays particle state.
//
// One aligned column per field, so the integration loop streams through memory and vectorises.
// Only the hot kinematic state lives here; the cold per-particle data a scene needs (colour for
// pictures, membrane membership) belongs to the policy that needs it.
#pragma once

#include <cmath>
#include <cstddef>
#include <array>
#include <numbers>

#include "mhbs/core/aligned_vector.hpp"

namespace mhbs {

template <class S>
struct particle_store {
    using scalar = S;

    aligned_vector<S> x, y;        // centre (m)
    aligned_vector<S> vx, vy;      // velocity at the half step (m/s)
    aligned_vector<S> w;           // angular velocity, counter-clockwise (rad/s)
    aligned_vector<S> rotation;    // accumulated rotation (rad), for pictures and analysis
    aligned_vector<S> fx, fy;      // unbalanced force (N)
    aligned_vector<S> torque;      // unbalanced moment (N m)
    aligned_vector<S> r;           // radius (m)
    aligned_vector<S> inv_m;       // 1 / mass (1/kg), density scaling included
    aligned_vector<S> inv_inertia; // 1 / moment of inertia (1/(kg m^2))

    [[nodiscard]] std::size_t size() const noexcept { return count_; }

    /// Adds a disc of unit thickness: m = rho pi r^2, I = m r^2 / 2.
    void add(double px, double py, double radius, double density) {
        const double mass = density * std::numbers::pi * radius * radius;
        const double inertia = 0.5 * mass * radius * radius;
        const std::size_t k = count_++;
        resize_columns(padded_size<S>(count_));
        x[k] = S(px);
        y[k] = S(py);
        r[k] = S(radius);
        inv_m[k] = S(1.0 / mass);
        inv_inertia[k] = S(1.0 / inertia);
    }

    [[nodiscard]] double mass(std::size_t k) const noexcept { return 1.0 / double(inv_m[k]); }
    [[nodiscard]] double inertia(std::size_t k) const noexcept { return 1.0 / double(inv_inertia[k]); }

    /// Multiplies all masses and inertias by factor (density scaling).
    void scale_mass_and_inertia(double factor) {
        for (std::size_t k = 0; k < count_; ++k) {
            inv_m[k] = S(double(inv_m[k]) / factor);
            inv_inertia[k] = S(double(inv_inertia[k]) / factor);
        }
    }

    [[nodiscard]] double kinetic_energy() const noexcept {
        double e = 0.0;
        for (std::size_t k = 0; k < count_; ++k) {
            const double v2 = double(vx[k]) * vx[k] + double(vy[k]) * vy[k];
            // A pinned disc (1/m = 0) does not move and carries no kinetic energy.
            if (inv_m[k] > S(0)) e += 0.5 * v2 / inv_m[k];
            if (inv_inertia[k] > S(0)) e += 0.5 * double(w[k]) * w[k] / inv_inertia[k];
        }
        return e;
    }

    /// Every column and the count, for checkpoints (core/archive.hpp).
    template <class Ar>
    void serialize(Ar& ar) {
        ar(x)(y)(vx)(vy)(w)(rotation)(fx)(fy)(torque)(r)(inv_m)(inv_inertia)(count_);
        if constexpr (Ar::reading)
            for (auto* c : columns())
                if (c->size() < count_) ar.fail("a particle column is shorter than the particle count");
    }

    void reserve(std::size_t n) {
        for (auto* c : columns()) c->reserve(padded_size<S>(n));
    }

private:
    std::size_t count_ = 0;

    auto columns() noexcept {
        return std::array<aligned_vector<S>*, 12>{&x, &y, &vx, &vy, &w, &rotation, &fx, &fy, &torque, &r,
                                                  &inv_m, &inv_inertia};
    }
    void resize_columns(std::size_t n) {
        // Padding entries get a harmless radius and mass so vector lanes past the end stay finite.
        if (x.size() >= n) return;
        for (auto* c : columns()) c->resize(n, S(0));
        for (std::size_t k = count_; k < n; ++k) {
            r[k] = S(1);
            inv_m[k] = S(1);
            inv_inertia[k] = S(1);
        }
    }
};

}  // namespace mhbs
