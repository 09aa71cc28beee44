// Rigid, frictionless line-segment walls (spec section 7) that may move at a prescribed velocity.
//
// Walls are few and the discs near them are few, so wall contacts are found from a near-wall
// list built at each neighbour rebuild and evaluated serially in list order: the load on each
// wall is then a deterministic sum, the same for any number of threads.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "mhbs/boundary/domain.hpp"
#include "mhbs/boundary/non_periodic.hpp"
#include "mhbs/core/error.hpp"
#include "mhbs/core/particle_store.hpp"

namespace mhbs::boundary {

struct wall {
    double x0, y0, x1, y1;      // end points (m)
    double vx = 0, vy = 0;      // velocity (m/s)
    double kn = 3.0e10;         // normal stiffness (N/m), Table 3
    double load_x = 0, load_y = 0;  // force the discs exerted on the wall in the last step (N)
};

namespace detail {

struct closest_point {
    double dx, dy, distance;  // from the closest wall point to the disc centre
};

inline closest_point closest_on_segment(const wall& w, double px, double py) noexcept {
    const double ex = w.x1 - w.x0, ey = w.y1 - w.y0;
    const double len2 = ex * ex + ey * ey;
    double t = len2 > 0 ? ((px - w.x0) * ex + (py - w.y0) * ey) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const double dx = px - (w.x0 + t * ex), dy = py - (w.y0 + t * ey);
    return {dx, dy, std::sqrt(dx * dx + dy * dy)};
}

inline double cross(double ax, double ay, double bx, double by) noexcept { return ax * by - ay * bx; }

/// True when the interiors of two segments cross (touching end points, as at a box corner, is fine).
inline bool segments_cross(const wall& a, const wall& b) noexcept {
    const double d1 = cross(a.x1 - a.x0, a.y1 - a.y0, b.x0 - a.x0, b.y0 - a.y0);
    const double d2 = cross(a.x1 - a.x0, a.y1 - a.y0, b.x1 - a.x0, b.y1 - a.y0);
    const double d3 = cross(b.x1 - b.x0, b.y1 - b.y0, a.x0 - b.x0, a.y0 - b.y0);
    const double d4 = cross(b.x1 - b.x0, b.y1 - b.y0, a.x1 - b.x0, a.y1 - b.y0);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

}  // namespace detail

class rigid_walls : public non_periodic {
public:

    std::vector<wall> walls;

    rigid_walls() = default;
    explicit rigid_walls(std::vector<wall> w) : walls(std::move(w)) {}

    /// Four walls enclosing [x0, x1] x [y0, y1]; order: bottom, right, top, left.
    static rigid_walls box(double x0, double y0, double x1, double y1, double kn = 3.0e10) {
        check_box("walls", x0, y0, x1, y1);
        return rigid_walls({{x0, y0, x1, y0, 0, 0, kn}, {x1, y0, x1, y1, 0, 0, kn},
                            {x1, y1, x0, y1, 0, 0, kn}, {x0, y1, x0, y0, 0, 0, kn}});
    }

    void validate() const {
        for (std::size_t a = 0; a < walls.size(); ++a) {
            const wall& w = walls[a];
            const std::string name = fmt::format("wall[{}]", a);
            for (double v : {w.x0, w.y0, w.x1, w.y1, w.vx, w.vy}) detail_check_finite(name, v);
            require_positive(name + ".kn", w.kn);
            if (w.x0 == w.x1 && w.y0 == w.y1)
                throw invalid_parameter(name, "has zero length (its end points coincide)");
            for (std::size_t b = a + 1; b < walls.size(); ++b)
                if (detail::segments_cross(w, walls[b]))
                    throw invalid_parameter(name, fmt::format("crosses wall[{}]; walls may meet only at end points", b));
        }
    }

    /// Near-wall list: discs within margin of a wall.
    template <class S>
    void rebuild(const particle_store<S>& p, double margin) {
        near_.clear();
        for (std::size_t k = 0; k < p.size(); ++k)
            for (std::size_t a = 0; a < walls.size(); ++a) {
                const auto c = detail::closest_on_segment(walls[a], double(p.x[k]), double(p.y[k]));
                if (c.distance < double(p.r[k]) + margin) near_.push_back({std::uint32_t(k), std::uint32_t(a)});
            }
        moved_since_rebuild_ = 0;
    }

    /// Adds wall forces to the discs and records the load on each wall (Eq.: Fn = kn * overlap).
    template <class S>
    void apply(particle_store<S>& p) {
        for (auto& w : walls) w.load_x = w.load_y = 0;
        for (const auto& e : near_) {
            wall& w = walls[e.wall];
            const auto c = detail::closest_on_segment(w, double(p.x[e.particle]), double(p.y[e.particle]));
            const double overlap = double(p.r[e.particle]) - c.distance;
            if (overlap <= 0 || c.distance <= 0) continue;
            const double f = w.kn * overlap / c.distance;
            p.fx[e.particle] += S(f * c.dx);
            p.fy[e.particle] += S(f * c.dy);
            w.load_x -= f * c.dx;
            w.load_y -= f * c.dy;
        }
    }

    /// Translational stiffness per degree of freedom that walls add to discs near them. Every disc
    /// of the near-wall list counts, touching or not: any disc that can reach a wall before the
    /// next rebuild is in that list, and a wall is far stiffer than a disc contact.
    template <class S>
    void add_stiffness(const particle_store<S>& p, std::vector<double>& kx, std::vector<double>& ky,
                       std::vector<double>&) const {
        for (const auto& e : near_) {
            const auto c = detail::closest_on_segment(walls[e.wall], double(p.x[e.particle]), double(p.y[e.particle]));
            if (c.distance <= 0) continue;
            const double nx = c.dx / c.distance, ny = c.dy / c.distance;
            kx[e.particle] += walls[e.wall].kn * nx * nx;
            ky[e.particle] += walls[e.wall].kn * ny * ny;
        }
    }

    /// Moves the walls; returns nothing to wrap (walls are not periodic).
    template <class S>
    void advance(particle_store<S>&, double dt) noexcept {
        double fastest = 0;
        for (auto& w : walls) {
            w.x0 += w.vx * dt;
            w.x1 += w.vx * dt;
            w.y0 += w.vy * dt;
            w.y1 += w.vy * dt;
            fastest = std::max(fastest, std::hypot(w.vx, w.vy) * dt);
        }
        moved_since_rebuild_ += fastest;
    }

    template <class Ar>
    void serialize(Ar& ar) {
        ar(walls)(near_)(moved_since_rebuild_);
    }

    /// Largest wall travel since the last rebuild (m), for the Verlet rebuild trigger.
    [[nodiscard]] double displacement_since_rebuild() const noexcept { return moved_since_rebuild_; }

private:
    struct near_entry {
        std::uint32_t particle, wall;
    };
    std::vector<near_entry> near_;
    double moved_since_rebuild_ = 0;

    static void detail_check_finite(const std::string& name, double v) { mhbs::detail::require_finite(name, v); }
};

}  // namespace mhbs::boundary
