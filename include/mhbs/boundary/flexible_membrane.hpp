// Biaxial boundary with flexible side membranes (spec section 7).
//
// Top and bottom platens are rigid frictionless walls. Each side is a chain of boundary discs
// (diameter d_min of the specimen) that the specimen pushes outward and the confining pressure
// pushes inward:
//   F_i = sigma_3 |x_{i+1} - x_{i-1}| / 2 along the inward normal of the segment i-1 -> i+1,
// with the end discs using their single segment. The sum telescopes: the horizontal membrane forces
// on a side add up to exactly sigma_3 times the current height, whatever the shape. Neighbouring
// chain discs are tied by soft tension-only springs (no compression, no bending), so the chain
// stays closed against escaping discs yet adds next to no stiffness. Chain discs do not touch each
// other; they touch specimen discs through the normal contact law, frictionless. Chain ends sit
// on the platen lines: they follow the platens vertically and are free horizontally. The other
// chain discs cannot cross a platen line: a chain crowded by axial strain otherwise sagged below
// the bottom platen and opened a hole at the corner that the specimen left through (two 1,500-disc
// runs at 1 MPa, 13.6 % strain). That contact is frictionless with the chain-specimen stiffness,
// and its reaction is part of the platen's load.
//
// Chain discs are integrated here (translation only, local damping), not in the particle store:
// they take no part in bonds, friction or neighbour search of the specimen.
#pragma once

#include <algorithm>
#include <array>
#include <tuple>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "mhbs/boundary/domain.hpp"
#include "mhbs/boundary/non_periodic.hpp"
#include "mhbs/boundary/rigid_walls.hpp"
#include "mhbs/core/error.hpp"
#include "mhbs/core/local_damping.hpp"
#include "mhbs/core/particle_store.hpp"
#include "mhbs/core/time_step.hpp"

namespace mhbs::boundary {

struct membrane_settings {
    double confining = 1.0e6;       // sigma_3 (Pa)
    double disc_radius = 3.0e-3;    // chain disc radius: d_min / 2 of the specimen (m)
    double spring_stiffness = 6.0e6;  // tension-only link stiffness (N/m): 1e-2 kn_p (1e-4 let discs escape)
    double contact_stiffness = 6.0e8; // chain-specimen normal stiffness (N/m): kn_p
    double damping = 0.7;           // local damping of chain discs
    double density = 2600.0;        // chain disc density (kg/m^3), density scaling applied on top
    double density_scaling = 1.0;
    double platen_stiffness = 3.0e10;  // Table 3

    void validate() const {
        require_non_negative("membrane.confining", confining);
        require_positive("membrane.disc_radius", disc_radius);
        require_non_negative("membrane.spring_stiffness", spring_stiffness);
        require_positive("membrane.contact_stiffness", contact_stiffness);
        require_in_half_open("membrane.damping", damping, 0.0, 1.0);
        require_positive("membrane.density", density);
        require_positive("membrane.density_scaling", density_scaling);
        require_positive("membrane.platen_stiffness", platen_stiffness);
    }
};

class flexible_membrane : public non_periodic {
public:

    struct chain {
        std::vector<double> x, y, vx, vy, fx, fy;
        double rest_length = 0;
        template <class Ar>
        void serialize(Ar& ar) {
            ar(x)(y)(vx)(vy)(fx)(fy)(rest_length);
        }
    };

    flexible_membrane() = default;

    /// A specimen occupying [x0, x1] x [y0, y1]: platens at y0 and y1, chains just outside x0 and x1.
    flexible_membrane(const membrane_settings& s, double x0, double y0, double x1, double y1) : s_(s) {
        s_.validate();
        check_box("membrane", x0, y0, x1, y1);
        const double w = x1 - x0;
        platens_ = rigid_walls({{x0 - 2 * w, y0, x1 + 2 * w, y0, 0, 0, s.platen_stiffness},
                                {x1 + 2 * w, y1, x0 - 2 * w, y1, 0, 0, s.platen_stiffness}});
        const double rc = s.disc_radius, h = y1 - y0;
        const double chain_discs = std::ceil(h / (2 * rc)) + 1;  // spacing <= chain disc diameter
        if (!(chain_discs <= 1e7))  // checked before the cast (a huge box was found by fuzzing)
            throw invalid_parameter("membrane", fmt::format("a box {} m high needs {:.3g} chain discs of radius {} m; at "
                                                            "most 1e7", h, chain_discs, rc));
        const auto n = std::size_t(chain_discs);
        for (int side = 0; side < 2; ++side) {
            chain& c = chains_[side];
            const double xc = side == 0 ? x0 - rc : x1 + rc;
            c.rest_length = h / double(n - 1);
            for (std::size_t k = 0; k < n; ++k) {
                c.x.push_back(xc);
                c.y.push_back(y0 + h * double(k) / double(n - 1));
            }
            c.vx.assign(n, 0);
            c.vy.assign(n, 0);
            c.fx.assign(n, 0);
            c.fy.assign(n, 0);
        }
        mass_ = s.density * s.density_scaling * std::numbers::pi * rc * rc;
    }

    void validate() const {
        s_.validate();
        platens_.validate();
    }

    // --- the biaxial interface ---------------------------------------------------------------

    [[nodiscard]] const membrane_settings& settings() const noexcept { return s_; }

    template <class Ar>
    void serialize(Ar& ar) {
        ar(s_)(platens_)(chains_)(near_)(self_near_)(mass_)(chain_moved_)(lateral_load_)(end_load_);
    }
    void set_confining(double sigma_3) {
        require_non_negative("membrane.confining", sigma_3);
        s_.confining = sigma_3;
    }
    [[nodiscard]] double confining() const noexcept { return s_.confining; }
    void set_top_velocity(double vy) noexcept { platens_.walls[1].vy = vy; }
    [[nodiscard]] double top_velocity() const noexcept { return platens_.walls[1].vy; }
    [[nodiscard]] double top() const noexcept { return platens_.walls[1].y0; }
    [[nodiscard]] double bottom() const noexcept { return platens_.walls[0].y0; }
    [[nodiscard]] double height() const noexcept { return top() - bottom(); }
    /// Compressive force on the top / bottom platen (N per unit thickness): the specimen discs'
    /// contacts plus the vertical reaction of the membrane ends that ride on the platen, as a load
    /// cell would measure it. Without the ends' share, the corner discs leaning on the end chain
    /// discs would make the two platens disagree by several per cent at rest.
    [[nodiscard]] double top_load() const noexcept { return platens_.walls[1].load_y + end_load_[1]; }
    [[nodiscard]] double bottom_load() const noexcept { return -(platens_.walls[0].load_y + end_load_[0]); }
    [[nodiscard]] const std::array<chain, 2>& chains() const noexcept { return chains_; }
    /// Mutable chains (for set-ups and tests); call rebuild() after moving chain discs.
    [[nodiscard]] std::array<chain, 2>& chains() noexcept { return chains_; }
    [[nodiscard]] const rigid_walls& platens() const noexcept { return platens_; }

    /// The side of the specimen as drawn: the chain's disc centres, bottom to top.
    [[nodiscard]] std::vector<std::array<double, 2>> side_outline(int side) const {
        std::vector<std::array<double, 2>> line;
        for (std::size_t k = 0; k < chains_[side].x.size(); ++k) line.push_back({chains_[side].x[k], chains_[side].y[k]});
        return line;
    }
    [[nodiscard]] std::string describe() const {
        return fmt::format("flexible membranes of {} chain discs a side at {:.4g} kPa", chains_[0].x.size(),
                           s_.confining / 1e3);
    }

    /// Specimen area: the polygon through the chain discs' centres, closed along the platens, less
    /// a strip one chain-disc radius wide along each chain. To first order this is the polygon
    /// through the discs' inner edges, which this used to build by offsetting each disc along its
    /// own normal; but a folded chain's kink has no normal, and eps_v of a 1,500-disc run jumped
    /// by 0.3 % within one history row and back 28 rows later. A fold of one spacing now changes
    /// the area by about 2 rc^2 (3e-5 of that specimen's area).
    [[nodiscard]] double specimen_area() const noexcept {
        double a = 0;
        const auto edge = [&a](double x0, double y0, double x1, double y1) { a += x0 * y1 - x1 * y0; };
        const chain& l = chains_[0];
        const chain& r = chains_[1];
        // Clockwise: up the left chain, across the top, down the right chain, back along the bottom.
        for (std::size_t k = 0; k + 1 < l.x.size(); ++k) edge(l.x[k], l.y[k], l.x[k + 1], l.y[k + 1]);
        edge(l.x.back(), l.y.back(), r.x.back(), r.y.back());
        for (std::size_t k = r.x.size() - 1; k > 0; --k) edge(r.x[k], r.y[k], r.x[k - 1], r.y[k - 1]);
        edge(r.x.front(), r.y.front(), l.x.front(), l.y.front());
        double strips = 0;
        for (const chain* c : {&l, &r})
            for (std::size_t k = 0; k + 1 < c->x.size(); ++k) strips += std::hypot(c->x[k + 1] - c->x[k], c->y[k + 1] - c->y[k]);
        return -0.5 * a - s_.disc_radius * strips;
    }

    /// Mean specimen width, area / height.
    [[nodiscard]] double mean_width() const noexcept { return specimen_area() / height(); }

    /// Width a platen carries: between the centres of the chain ends riding on it, where the
    /// confining pressure line meets the platen. Dividing each platen's load by its own width makes
    /// a trapezoidal specimen read sigma_3 on both platens at isotropic equilibrium (the offset
    /// membranes' vertical resultant is sigma_3 times the difference of the two widths).
    [[nodiscard]] double platen_width(bool top_platen) const noexcept {
        return top_platen ? chains_[1].x.back() - chains_[0].x.back() : chains_[1].x.front() - chains_[0].x.front();
    }

    /// Horizontal force the specimen puts on one side's chain through contacts (N), last step.
    [[nodiscard]] double lateral_load(int side) const noexcept { return lateral_load_[side]; }

    /// Horizontal force of the confining pressure on one side (N): sigma_3 times the height exactly.
    [[nodiscard]] double confining_force(int side) const noexcept {
        double f = 0;
        for (std::size_t k = 0; k < chains_[side].x.size(); ++k) f += confining_on(side, k)[0];
        return std::abs(f);
    }

    /// How far the chains are from equilibrium, last step: the mean net force on a chain disc
    /// (contacts, confining force, springs, platens; horizontal only at the two ends, which ride on
    /// the platens) over the mean confining force on one. Zero for a membrane at rest. The lateral
    /// load is no such measure: at rest it differs from sigma_3 H by the springs and the ends'
    /// platen contacts (0.5 % at 6 % axial strain).
    [[nodiscard]] double side_unbalance() const noexcept {
        double net = 0, confining = 0;
        for (int side = 0; side < 2; ++side) {
            const chain& c = chains_[side];
            const std::size_t n = c.x.size();
            for (std::size_t k = 0; k < n; ++k) {
                net += (k == 0 || k + 1 == n) ? std::abs(c.fx[k]) : std::hypot(c.fx[k], c.fy[k]);
                const auto f = confining_on(side, k);
                confining += std::hypot(f[0], f[1]);
            }
        }
        return confining > 0 ? net / confining : 0.0;
    }

    /// The membrane's own share of the lateral stress: the springs' resultant along the inward
    /// normals, relative to the confining forces (spec: below 1 % up to 15 % axial strain).
    [[nodiscard]] double internal_stress_ratio() const noexcept {
        double springs = 0, confining = 0;
        for (int side = 0; side < 2; ++side)
            for (std::size_t k = 0; k < chains_[side].x.size(); ++k) {
                const auto [sx, sy] = spring_on(side, k);
                const auto [nx, ny] = inward_normal(side, k);
                springs += std::abs(sx * nx + sy * ny);
                const auto f = confining_on(side, k);
                confining += std::hypot(f[0], f[1]);
            }
        return confining > 0 ? springs / confining : 0.0;
    }

    // --- the Boundary concept ----------------------------------------------------------------

    template <class S>
    void rebuild(const particle_store<S>& p, double margin) {
        platens_.rebuild(p, margin);
        near_.clear();
        // Bin specimen discs, then query the cells around each chain disc.
        const auto d = bounding_domain(p);
        double r_max = 0;
        for (std::size_t k = 0; k < p.size(); ++k) r_max = std::max(r_max, double(p.r[k]));
        double cell = r_max + s_.disc_radius + margin + 1e-12;
        // Keep the grid no larger than a few cells per disc, whatever the spread (a disc far away
        // would otherwise ask for a grid, or an integer, beyond any size: found by fuzzing).
        while (((d.x1 - d.x0) / cell + 1) * ((d.y1 - d.y0) / cell + 1) > 4.0 * double(p.size()) + 64) cell *= 1.5;
        const auto nx = std::int64_t((d.x1 - d.x0) / cell) + 1, ny = std::int64_t((d.y1 - d.y0) / cell) + 1;
        std::vector<std::vector<std::uint32_t>> bins(std::size_t(nx * ny));
        for (std::size_t k = 0; k < p.size(); ++k) {
            const auto cx = std::int64_t(std::clamp((double(p.x[k]) - d.x0) / cell, 0.0, double(nx - 1)));
            const auto cy = std::int64_t(std::clamp((double(p.y[k]) - d.y0) / cell, 0.0, double(ny - 1)));
            bins[std::size_t(cy * nx + cx)].push_back(std::uint32_t(k));
        }
        for (int side = 0; side < 2; ++side) {
            const chain& c = chains_[side];
            for (std::size_t k = 0; k < c.x.size(); ++k) {
                const auto cx = std::int64_t(std::floor(std::clamp((c.x[k] - d.x0) / cell, -2.0, double(nx) + 1)));
                const auto cy = std::int64_t(std::floor(std::clamp((c.y[k] - d.y0) / cell, -2.0, double(ny) + 1)));
                for (std::int64_t qy = cy - 1; qy <= cy + 1; ++qy)
                    for (std::int64_t qx = cx - 1; qx <= cx + 1; ++qx) {
                        if (qx < 0 || qy < 0 || qx >= nx || qy >= ny) continue;
                        for (std::uint32_t q : bins[std::size_t(qy * nx + qx)]) {
                            const double reach = double(p.r[q]) + s_.disc_radius + margin;
                            const double dx = double(p.x[q]) - c.x[k], dy = double(p.y[q]) - c.y[k];
                            if (dx * dx + dy * dy < reach * reach)
                                near_.push_back({std::uint8_t(side), std::uint32_t(k), q});
                        }
                    }
            }
        }
        // Fixed order whatever the binning: by side, chain disc, specimen disc.
        std::sort(near_.begin(), near_.end(), [](const near_entry& a, const near_entry& b) {
            return std::tie(a.side, a.link, a.particle) < std::tie(b.side, b.link, b.particle);
        });
        // Chain discs that are not neighbours repel: without it a chain shortened by axial strain
        // folds, crosses itself and forms a loop that the confining pressure inflates (seen on a
        // 6,000-disc test at 10 % strain). Neighbours keep their tension-only spring only.
        self_near_.clear();
        const double reach = 2 * s_.disc_radius + margin;
        for (int side = 0; side < 2; ++side) {
            const chain& c = chains_[side];
            for (std::size_t a = 0; a < c.x.size(); ++a)
                for (std::size_t b = a + 2; b < c.x.size(); ++b) {
                    const double dx = c.x[b] - c.x[a], dy = c.y[b] - c.y[a];
                    if (dx * dx + dy * dy < reach * reach)
                        self_near_.push_back({std::uint8_t(side), std::uint32_t(a), std::uint32_t(b)});
                }
        }
        chain_moved_ = 0;
    }

    template <class S>
    void apply(particle_store<S>& p) {
        platens_.apply(p);
        lateral_load_ = {0.0, 0.0};
        for (auto& c : chains_) {
            std::fill(c.fx.begin(), c.fx.end(), 0.0);
            std::fill(c.fy.begin(), c.fy.end(), 0.0);
        }
        for (const auto& e : near_) {
            chain& c = chains_[e.side];
            const double dx = double(p.x[e.particle]) - c.x[e.link], dy = double(p.y[e.particle]) - c.y[e.link];
            const double dist = std::hypot(dx, dy);
            const double overlap = double(p.r[e.particle]) + s_.disc_radius - dist;
            if (overlap <= 0 || dist <= 0) continue;
            const double f = s_.contact_stiffness * overlap / dist;
            p.fx[e.particle] += S(f * dx);
            p.fy[e.particle] += S(f * dy);
            c.fx[e.link] -= f * dx;
            c.fy[e.link] -= f * dy;
            lateral_load_[e.side] += std::abs(f * dx);
        }
        for (const auto& e : self_near_) {
            chain& c = chains_[e.side];
            const double dx = c.x[e.b] - c.x[e.a], dy = c.y[e.b] - c.y[e.a];
            const double dist = std::hypot(dx, dy);
            const double overlap = 2 * s_.disc_radius - dist;
            if (overlap <= 0 || dist <= 0) continue;
            const double f = s_.contact_stiffness * overlap / dist;
            c.fx[e.b] += f * dx;
            c.fy[e.b] += f * dy;
            c.fx[e.a] -= f * dx;
            c.fy[e.a] -= f * dy;
        }
        std::array<double, 2> on_platens{};  // what the interior chain discs push on each platen
        for (int side = 0; side < 2; ++side) {
            chain& c = chains_[side];
            for (std::size_t k = 0; k < c.x.size(); ++k) {
                const auto f = confining_on(side, k);
                const auto [sx, sy] = spring_on(side, k);
                c.fx[k] += f[0] + sx;
                c.fy[k] += f[1] + sy;
            }
            for (std::size_t k = 1; k + 1 < c.x.size(); ++k) {
                const double below = bottom() - c.y[k], above = c.y[k] - top();
                if (below > 0) {
                    c.fy[k] += s_.contact_stiffness * below;
                    on_platens[0] -= s_.contact_stiffness * below;
                } else if (above > 0) {
                    c.fy[k] -= s_.contact_stiffness * above;
                    on_platens[1] += s_.contact_stiffness * above;
                }
            }
        }
        end_load_ = {chains_[0].fy.front() + chains_[1].fy.front() + on_platens[0],
                     chains_[0].fy.back() + chains_[1].fy.back() + on_platens[1]};
    }

    template <class S>
    void add_stiffness(const particle_store<S>& p, std::vector<double>& kx, std::vector<double>& ky,
                       std::vector<double>& kr) const {
        platens_.add_stiffness(p, kx, ky, kr);
        for (const auto& e : near_) {
            const chain& c = chains_[e.side];
            const double dx = double(p.x[e.particle]) - c.x[e.link], dy = double(p.y[e.particle]) - c.y[e.link];
            const double d2 = dx * dx + dy * dy;
            if (d2 <= 0) continue;
            kx[e.particle] += s_.contact_stiffness * dx * dx / d2;
            ky[e.particle] += s_.contact_stiffness * dy * dy / d2;
        }
    }

    /// Bound for the chain discs themselves: each may touch a few specimen discs.
    [[nodiscard]] critical_step critical_time_step() const noexcept {
        std::vector<int> touching[2];
        critical_step best;
        for (int side = 0; side < 2; ++side) touching[side].assign(chains_[side].x.size(), 0);
        for (const auto& e : near_) ++touching[e.side][e.link];
        for (const auto& e : self_near_) {
            ++touching[e.side][e.a];
            ++touching[e.side][e.b];
        }
        for (int side = 0; side < 2; ++side)
            for (std::size_t k = 0; k < chains_[side].x.size(); ++k) {
                // + 1: a platen, which an interior disc may touch at any time
                const double kt = (touching[side][k] + 1) * s_.contact_stiffness + 2 * s_.spring_stiffness;
                const double dt = std::sqrt(mass_ / kt);
                if (dt < best.dt) best = {dt, k, kt, false, true};
            }
        return best;
    }

    template <class S>
    void advance(particle_store<S>& p, double dt) noexcept {
        const double before_top = top(), before_bottom = bottom();
        platens_.advance(p, dt);
        const double a = s_.damping;
        double moved = 0;
        for (auto& c : chains_) {
            const std::size_t n = c.x.size();
            for (std::size_t k = 0; k < n; ++k) {
                c.vx[k] += local_damping_force(c.fx[k], c.vx[k], a) / mass_ * dt;
                c.x[k] += c.vx[k] * dt;
                if (k == 0 || k + 1 == n) continue;
                c.vy[k] += local_damping_force(c.fy[k], c.vy[k], a) / mass_ * dt;
                c.y[k] += c.vy[k] * dt;
                moved = std::max(moved, std::hypot(c.vx[k], c.vy[k]) * dt);
            }
            // Chain ends ride on the platens.
            c.y[0] += bottom() - before_bottom;
            c.y[n - 1] += top() - before_top;
            c.vy[0] = c.vy[n - 1] = 0;
            moved = std::max({moved, std::abs(c.vx[0]) * dt, std::abs(c.vx[n - 1]) * dt});
        }
        chain_moved_ += moved;
    }

    [[nodiscard]] double displacement_since_rebuild() const noexcept {
        return std::max(platens_.displacement_since_rebuild(), chain_moved_);
    }

private:
    struct near_entry {
        std::uint8_t side;
        std::uint32_t link, particle;
    };

    membrane_settings s_;
    rigid_walls platens_;
    std::array<chain, 2> chains_;
    std::vector<near_entry> near_;
    struct chain_pair {
        std::uint8_t side;
        std::uint32_t a, b;  // two discs of one chain, b >= a + 2
    };
    std::vector<chain_pair> self_near_;
    double mass_ = 1;
    double chain_moved_ = 0;
    std::array<double, 2> lateral_load_{};
    std::array<double, 2> end_load_{};  // chain's vertical push on the bottom / top platen: end discs and contacts

    /// Unit inward normal at chain disc k: the segment k-1 -> k+1 turned towards the specimen.
    [[nodiscard]] std::array<double, 2> inward_normal(int side, std::size_t k) const noexcept {
        const chain& c = chains_[side];
        const std::size_t lo = k == 0 ? 0 : k - 1, hi = std::min(k + 1, c.x.size() - 1);
        const double dx = c.x[hi] - c.x[lo], dy = c.y[hi] - c.y[lo];
        const double len = std::hypot(dx, dy);
        if (len <= 0) return {side == 0 ? 1.0 : -1.0, 0.0};
        return side == 0 ? std::array{dy / len, -dx / len} : std::array{-dy / len, dx / len};
    }

    /// sigma_3 |x_{k+1} - x_{k-1}| / 2 along the inward normal (one segment at the ends).
    [[nodiscard]] std::array<double, 2> confining_on(int side, std::size_t k) const noexcept {
        const chain& c = chains_[side];
        const std::size_t lo = k == 0 ? 0 : k - 1, hi = std::min(k + 1, c.x.size() - 1);
        const double dx = c.x[hi] - c.x[lo], dy = c.y[hi] - c.y[lo];
        const double h = 0.5 * s_.confining;
        return side == 0 ? std::array{h * dy, -h * dx} : std::array{-h * dy, h * dx};
    }

    /// Tension-only springs to both neighbours (rest length = initial spacing).
    [[nodiscard]] std::array<double, 2> spring_on(int side, std::size_t k) const noexcept {
        const chain& c = chains_[side];
        double fx = 0, fy = 0;
        for (std::size_t q : {k - 1, k + 1}) {
            if (q >= c.x.size()) continue;  // k - 1 wraps for k = 0
            const double dx = c.x[q] - c.x[k], dy = c.y[q] - c.y[k];
            const double len = std::hypot(dx, dy);
            const double stretch = len - c.rest_length;
            if (stretch <= 0 || len <= 0) continue;
            fx += s_.spring_stiffness * stretch * dx / len;
            fy += s_.spring_stiffness * stretch * dy / len;
        }
        return {fx, fy};
    }
};

}  // namespace mhbs::boundary
