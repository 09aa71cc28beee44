// Biaxial boundary with rigid side walls held at sigma_3 (spec section 7: the rigid-wall servo
// policy, for comparison with the flexible membranes).
//
// Four frictionless walls whose corners always meet: the bottom platen is fixed, the top one moves
// as the protocol sets it, and each side wall is a damped body driven by the load the discs put on
// it against sigma_3 times the current height (a stress-controlled wall, like the consolidating
// platen). Its mass is four times the smallest that keeps its own contacts (about one per mean
// diameter of height, at the wall stiffness) stable at the step used. With frictionless rigid
// walls nothing carries vertical load but the platens, so both platens read the same stress.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "mhbs/boundary/damped_servo.hpp"
#include "mhbs/boundary/domain.hpp"
#include "mhbs/boundary/non_periodic.hpp"
#include "mhbs/boundary/rigid_walls.hpp"
#include "mhbs/core/error.hpp"
#include "mhbs/core/particle_store.hpp"

namespace mhbs::boundary {

struct servo_wall_settings {
    double confining = 1.0e6;          // sigma_3 (Pa)
    double platen_stiffness = 3.0e10;  // every wall, Table 3
    double damping = 0.7;              // local damping of the side walls' motion

    void validate() const {
        require_non_negative("walls.confining", confining);
        require_positive("walls.platen_stiffness", platen_stiffness);
        require_in_half_open("walls.damping", damping, 0.0, 1.0);
    }
};

class servo_walls : public non_periodic {
public:

    servo_walls() = default;
    servo_walls(const servo_wall_settings& s, double x0, double y0, double x1, double y1)
        : s_(s), walls_(rigid_walls::box(x0, y0, x1, y1, s.platen_stiffness)) {
        s_.validate();
    }

    void validate() const {
        s_.validate();
        walls_.validate();
    }

    // --- the biaxial interface (as flexible_membrane) -------------------------------------------

    [[nodiscard]] const servo_wall_settings& settings() const noexcept { return s_; }

    template <class Ar>
    void serialize(Ar& ar) {
        ar(s_)(walls_)(mean_diameter_);
    }
    void set_confining(double sigma_3) {
        require_non_negative("walls.confining", sigma_3);
        s_.confining = sigma_3;
    }
    [[nodiscard]] double confining() const noexcept { return s_.confining; }
    void set_top_velocity(double vy) noexcept { walls_.walls[top_wall].vy = vy; }
    [[nodiscard]] double top_velocity() const noexcept { return walls_.walls[top_wall].vy; }
    [[nodiscard]] double top() const noexcept { return walls_.walls[top_wall].y0; }
    [[nodiscard]] double bottom() const noexcept { return walls_.walls[bottom_wall].y0; }
    [[nodiscard]] double height() const noexcept { return top() - bottom(); }
    [[nodiscard]] double left() const noexcept { return walls_.walls[left_wall].x0; }
    [[nodiscard]] double right() const noexcept { return walls_.walls[right_wall].x0; }
    [[nodiscard]] double top_load() const noexcept { return walls_.walls[top_wall].load_y; }
    [[nodiscard]] double bottom_load() const noexcept { return -walls_.walls[bottom_wall].load_y; }
    /// Horizontal force the discs put on the left (0) or right (1) wall (N per unit thickness).
    [[nodiscard]] double lateral_load(int side) const noexcept {
        return side == 0 ? -walls_.walls[left_wall].load_x : walls_.walls[right_wall].load_x;
    }
    /// How far the walls are from their target, last step: the larger relative error of the two
    /// lateral loads against sigma_3 H (a wall at rest carries exactly its target).
    [[nodiscard]] double side_unbalance() const noexcept {
        const double target = s_.confining * height();
        return target > 0 ? std::max(std::abs(lateral_load(0) - target), std::abs(lateral_load(1) - target)) / target
                          : 0.0;
    }
    [[nodiscard]] double specimen_area() const noexcept { return (right() - left()) * height(); }
    [[nodiscard]] double mean_width() const noexcept { return right() - left(); }
    [[nodiscard]] double platen_width(bool) const noexcept { return right() - left(); }
    /// The side of the specimen as drawn: the wall line, bottom to top.
    [[nodiscard]] std::vector<std::array<double, 2>> side_outline(int side) const {
        const double x = side == 0 ? left() : right();
        return {{x, bottom()}, {x, top()}};
    }
    [[nodiscard]] std::string describe() const {
        return fmt::format("rigid side walls held at {:.4g} kPa", s_.confining / 1e3);
    }

    // --- the Boundary concept --------------------------------------------------------------------

    template <class S>
    void rebuild(const particle_store<S>& p, double margin) {
        walls_.rebuild(p, margin);
        if (mean_diameter_ == 0 && p.size() > 0) {
            double sum = 0;
            for (std::size_t k = 0; k < p.size(); ++k) sum += 2.0 * double(p.r[k]);
            mean_diameter_ = sum / double(p.size());
        }
    }

    template <class S>
    void apply(particle_store<S>& p) {
        walls_.apply(p);
    }

    template <class S>
    void add_stiffness(const particle_store<S>& p, std::vector<double>& kx, std::vector<double>& ky,
                       std::vector<double>& kr) const {
        walls_.add_stiffness(p, kx, ky, kr);
    }

    template <class S>
    void advance(particle_store<S>& p, double dt) {
        // Side walls: damped bodies driven by (disc load - sigma_3 H), outward positive.
        const double mass = 4.0 * (height() / std::max(mean_diameter_, 1e-9)) * s_.platen_stiffness * dt * dt;
        for (int side = 0; side < 2; ++side) {
            wall& w = walls_.walls[side == 0 ? left_wall : right_wall];
            const double outward = lateral_load(side) - s_.confining * height();
            double v = side == 0 ? -w.vx : w.vx;  // outward speed
            v = damped_servo{s_.damping}.next_velocity(v, outward, mass, dt);
            w.vx = side == 0 ? -v : v;
        }
        walls_.advance(p, dt);
        // Keep the corners joined: platens span the side walls, side walls span the platens.
        auto& b = walls_.walls[bottom_wall];
        auto& r = walls_.walls[right_wall];
        auto& t = walls_.walls[top_wall];
        auto& l = walls_.walls[left_wall];
        b.x0 = t.x1 = l.x0;
        b.x1 = t.x0 = r.x0;
        r.x1 = r.x0;
        l.x1 = l.x0;
        b.y1 = b.y0;
        t.y1 = t.y0;
        r.y0 = l.y1 = b.y0;
        r.y1 = l.y0 = t.y0;
    }

    [[nodiscard]] double displacement_since_rebuild() const noexcept { return walls_.displacement_since_rebuild(); }

private:
    // rigid_walls::box order: bottom, right, top, left.
    static constexpr std::size_t bottom_wall = 0, right_wall = 1, top_wall = 2, left_wall = 3;
    servo_wall_settings s_;
    rigid_walls walls_;
    double mean_diameter_ = 0;
};

}  // namespace mhbs::boundary
