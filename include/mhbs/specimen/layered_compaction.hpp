// Specimen generation by multi-layer under-compaction (Jiang 2003 after Ladd 1978; spec section 8).
//
// Layers are made bottom-up, each in a slot that ends at the top wall's position
//   h_i = (H / N) ((i - 1) + (1 + U_i)),   U_i = U_1 - (U_1 - U_N) (i - 1) / (N - 1),  U_N = 0.
// A layer's discs are placed at random, without overlap, at a reduced radius in its slot and grown
// to full size there, so the layer densifies evenly; the lid-flattened top of the layer below is
// taken off first and re-placed with the new layer, so layers meet in a rough interface rather
// than against a flat one (which packed as loosely as a platen's strip; docs/model.md). The
// number of discs follows from the target planar void ratio, e_p = W H / A_solid - 1, so when the
// last wall position is H the whole specimen has the target void ratio by construction; what
// generation has to achieve is a packing that fits that height without large overlaps, with even
// layers. Generation is quasi-static bookkeeping, not physics of the test, so it uses density
// scaling and low friction (friction 0 gives denser packings).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "mhbs/boundary/rigid_walls.hpp"
#include "mhbs/core/error.hpp"
#include "mhbs/core/packing.hpp"
#include "mhbs/scene/scenes.hpp"
#include "mhbs/specimen/band_area.hpp"
#include "mhbs/specimen/size_distribution.hpp"

namespace mhbs::specimen {

struct generation_settings {
    double width = 0.82;       // specimen width W (m), Table 3
    double height = 1.64;      // specimen height H (m), Table 3
    double void_ratio = 0.27;  // target planar void ratio e_p, Table 3
    size_distribution psd = size_distribution::uniform();
    int layers = 5;                 // N
    double under_compaction = 0.0;  // U_1 of the first pass; negative values over-compact the lower layers
    int tuning_passes = 2;          // extra passes that re-tune the layers while they differ by more than 1 %
    double friction = 0.0;          // inter-particle friction while generating (0: densest, most even)
    double density = 2600.0;        // rho_s (kg/m^3)
    double density_scaling = 100.0; // mass scaling while generating (quasi-static, faster)
    int compaction_steps = 3000;    // steps for the top wall's travel per layer (more if the cap below binds)
    double max_lid_speed = 2.0;     // top wall speed cap while compacting (m/s)
    int relax_steps = 3000;         // at most this many steps to settle each layer (for_particles scales it)
    double skin = 1.0;              // top of each layer (in d_max) re-dropped with the next one; 0: none
    double drop_scale = 0.65;       // radius at which a layer's discs are drawn (packing fraction about 0.33), before they grow
    int growth_stages = 10;         // steps of growth to full radius; 0: drawn full size, lid compaction only
    std::uint64_t seed = 1;
    int threads = 0;

    template <class Ar>
    void serialize(Ar& ar) {
        ar(width)(height)(void_ratio)(psd)(layers)(under_compaction)(tuning_passes)(friction)(density);
        ar(density_scaling)(compaction_steps)(max_lid_speed)(relax_steps)(skin)(drop_scale)(growth_stages)(seed)(threads);
    }

    /// Width and height (aspect 1:2) for about n discs at the distribution and void ratio.
    static generation_settings for_particles(std::size_t n, double void_ratio = 0.27,
                                             size_distribution psd = size_distribution::uniform()) {
        require_in_closed("particles", double(n), 50.0, 1.0e6);
        generation_settings s;
        s.psd = psd;
        s.void_ratio = void_ratio;
        const double area = double(n) * psd.mean_area() * (1.0 + void_ratio);
        s.width = std::sqrt(area / 2.0);
        s.height = 2.0 * s.width;
        // A layer settles in a time that grows with its height in discs (about sqrt(n) at a fixed
        // layer count): 3,000 steps settle a 1,500-disc specimen's layers, but left the 24,000-disc
        // layers unsettled (max overlap 0.095 r_mean, layer void ratios 0.243 to 0.297 on seed 1;
        // with 12,000 steps 0.0005 r_mean and 0.268 to 0.273, docs/reliability.md).
        s.relax_steps = int(std::lround(3000.0 * std::max(1.0, std::sqrt(double(n) / 1500.0))));
        return s;
    }

    /// Smallest planar void ratio accepted: random packings of polydisperse frictionless discs
    /// jam near a packing fraction of 0.84 (e_p about 0.19); denser targets are refused up front.
    static constexpr double void_ratio_min = 0.19;
    static constexpr double void_ratio_max = 1.0;

    void validate() const {
        require_positive("specimen.width", width);
        require_positive("specimen.height", height);
        require_in_closed("specimen.void_ratio", void_ratio, void_ratio_min, void_ratio_max,
                          " (denser targets are unreachable for random disc packings)");
        require_in_closed("specimen.layers", layers, 1, 50);
        require_in_open("specimen.under_compaction", under_compaction, -0.5, 1.0);
        require_in_closed("specimen.tuning_passes", tuning_passes, 0, 10);
        require_non_negative("specimen.friction", friction);
        require_positive("specimen.density", density);
        require_positive("specimen.density_scaling", density_scaling);
        require_positive("specimen.compaction_steps", compaction_steps);
        require_positive("specimen.relax_steps", relax_steps);
        require_in_closed("specimen.skin", skin, 0.0, 3.0);
        require_in_closed("specimen.drop_scale", drop_scale, 0.5, 1.0);
        require_in_closed("specimen.growth_stages", growth_stages, 0, 100);
        require_positive("specimen.max_lid_speed", max_lid_speed);
        if (width < 4 * psd.d_max() || height < 4 * psd.d_max())
            throw invalid_parameter("specimen.width", width,
                                    fmt::format(">= 4 d_max ({} m) in both directions", 4 * psd.d_max()));
    }

    [[nodiscard]] std::size_t particle_count() const noexcept {
        return std::size_t(std::llround(width * height / ((1.0 + void_ratio) * psd.mean_area())));
    }
};

struct generated_specimen {
    packing discs;                        // at rest between the walls of the box [0, W] x [0, H]
    std::vector<double> layer_void_ratios;  // of the N equal-height bands, bottom to top
    double void_ratio = 0;                // W H / solid area - 1
    double max_overlap = 0;               // largest disc-disc overlap / mean radius
    double mean_radius = 0;
    double under_compaction = 0;          // U_1 of the pass kept
    std::int64_t steps = 0;
};

/// Called after each layer: (layer index from 1, layers, steps so far).
using generation_progress = std::function<void(int, int, std::int64_t)>;

namespace detail {

/// Random non-overlapping placement of discs in [0, W] x [y0, y0 + h), growing h if crowded.
/// Discs already in `p` before `first_new` with centres above y0 - 2 d_max are obstacles too, so
/// a layer dropped onto a rough top fills its hollows.
inline void drop_layer(packing& p, const std::vector<double>& radii, double width, double y0, double& h,
                       std::mt19937_64& rng, bool floor_is_wall) {
    const std::size_t first = p.size();
    double r_max = 0;
    for (const double r : radii) r_max = std::max(r_max, r);
    std::vector<std::size_t> near;
    for (std::size_t k = 0; k < first; ++k)
        if (p.y[k] + p.r[k] > y0 - 2.0 * r_max) near.push_back(k);
    const auto overlaps = [&p](std::size_t k, double x, double y, double r) {
        const double dx = p.x[k] - x, dy = p.y[k] - y, reach = p.r[k] + r;
        return dx * dx + dy * dy < reach * reach;
    };
    auto uniform = [&rng](double a, double b) { return a + (b - a) * (double(rng() >> 11) * 0x1.0p-53); };
    for (const double r : radii) {
        for (int attempt = 0;; ++attempt) {
            if (attempt > 0 && attempt % 500 == 0) h *= 1.1;
            const double x = uniform(r, width - r), y = uniform(y0 + (floor_is_wall ? r : 0.0), y0 + h - r);
            bool free = true;
            for (std::size_t k = first; k < p.size() && free; ++k) free = !overlaps(k, x, y, r);
            for (std::size_t k = 0; k < near.size() && free; ++k) free = !overlaps(near[k], x, y, r);
            if (free) {
                p.add(x, y, r);
                break;
            }
        }
    }
}

/// Takes out the highest discs of the packing, `wanted` of solid area, and returns their radii and
/// the lowest centre taken. The lid leaves a flat, loose top, and a layer dropped onto it packs
/// loosely against it as against a wall; without that skin the layer ends in the rough surface of
/// its interior. Taking a set solid area rather than a height keeps the next slot as dense as the
/// layer (a loose skin taken by height left the top layer's void ratio 0.012 above the others at
/// 6,000 discs; one estimated from the strip below added its noise to every layer).
inline std::pair<std::vector<double>, double> take_skin(packing& p, double top, double wanted) {
    std::vector<std::size_t> order(p.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&p](std::size_t a, std::size_t b) { return p.y[a] > p.y[b]; });
    std::vector<char> taken(p.size(), 0);
    std::vector<double> radii;
    double solid = 0, cut = top;
    for (std::size_t k : order) {
        if (solid >= wanted) break;
        taken[k] = 1;
        radii.push_back(p.r[k]);
        solid += std::numbers::pi * p.r[k] * p.r[k];
        cut = p.y[k];
    }
    packing kept;
    for (std::size_t k = 0; k < p.size(); ++k)
        if (!taken[k]) kept.add(p.x[k], p.y[k], p.r[k]);
    kept.box_x0 = p.box_x0;
    kept.box_y0 = p.box_y0;
    kept.box_x1 = p.box_x1;
    kept.box_y1 = p.box_y1;
    p = std::move(kept);
    return {std::move(radii), cut};
}

/// The discs in serpentine order of rows of cells: neighbours in space become neighbours in
/// memory, so a simulation's contact loop gathers from nearby cache lines (measured: about 1.2x
/// on the 24,000-disc frictional step).
inline packing spatially_ordered(const packing& p, double cell) {
    std::vector<std::size_t> order(p.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    auto key = [&](std::size_t k) {
        const auto row = std::int64_t(std::floor((p.y[k] - p.box_y0) / cell));
        const auto col = std::int64_t(std::floor((p.x[k] - p.box_x0) / cell));
        return std::make_pair(row, row % 2 ? -col : col);
    };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
    packing q;
    q.box_x0 = p.box_x0;
    q.box_y0 = p.box_y0;
    q.box_x1 = p.box_x1;
    q.box_y1 = p.box_y1;
    for (std::size_t k : order) q.add(p.x[k], p.y[k], p.r[k]);
    return q;
}

inline std::vector<double> band_void_ratios(const packing& p, double width, double height, int bands) {
    std::vector<double> e(static_cast<std::size_t>(bands));
    for (int b = 0; b < bands; ++b) {
        const double lo = height * b / bands, hi = height * (b + 1) / bands;
        double solid = 0;
        for (std::size_t k = 0; k < p.size(); ++k) solid += disc_area_in_band(p.y[k], p.r[k], lo, hi);
        e[std::size_t(b)] = width * (hi - lo) / solid - 1.0;
    }
    return e;
}

}  // namespace detail

namespace detail {

inline generated_specimen generate_pass(const generation_settings& s, double u1, const std::vector<double>& shares,
                                        const generation_progress& progress) {
    s.validate();
    const std::size_t n = s.particle_count();
    std::mt19937_64 rng(s.seed);
    const std::vector<double> radii = s.psd.sample_radii(n, rng);
    // The height that gives the target void ratio exactly for the radii drawn (W kept).
    double solid_area = 0;
    for (double r : radii) solid_area += std::numbers::pi * r * r;
    const double height = (1.0 + s.void_ratio) * solid_area / s.width;

    // Every layer gets its share of the solid area (largest discs first, each to the layer with the
    // least area for its share so far), so equal shares and layer heights mean equal layer void
    // ratios; the order within a layer stays random.
    std::vector<std::vector<double>> layer_of(static_cast<std::size_t>(s.layers));
    {
        std::vector<std::size_t> order(n);
        for (std::size_t k = 0; k < n; ++k) order[k] = k;
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return radii[a] > radii[b]; });
        std::vector<double> area(static_cast<std::size_t>(s.layers), 0.0);
        std::vector<std::vector<std::size_t>> members(static_cast<std::size_t>(s.layers));
        for (std::size_t k : order) {
            std::size_t target = 0;
            for (std::size_t l = 1; l < area.size(); ++l)
                if (area[l] / shares[l] < area[target] / shares[target]) target = l;
            area[target] += radii[k] * radii[k];
            members[target].push_back(k);
        }
        for (std::size_t l = 0; l < members.size(); ++l) {
            std::sort(members[l].begin(), members[l].end());  // back to the random draw order
            for (std::size_t k : members[l]) layer_of[l].push_back(radii[k]);
        }
    }

    using scene = frictional_scene<double>;
    scene::settings sim_settings;
    sim_settings.contact.particle.mu = s.friction;
    sim_settings.density = s.density;
    sim_settings.time_step.density_scaling = s.density_scaling;
    sim_settings.threads = s.threads;

    generated_specimen out;
    packing p;
    const int layers = s.layers;
    double previous_target = 0, previous_fraction = 0;
    for (int layer = 1; layer <= layers; ++layer) {
        std::vector<double> layer_radii = layer_of[std::size_t(layer - 1)];
        double base = layer > 1 ? previous_target : 0.0;
        if (layer > 1 && s.skin > 0) {
            auto [skin, cut] = detail::take_skin(p, previous_target, previous_fraction * s.width * s.skin * s.psd.d_max());
            layer_radii.insert(layer_radii.begin(), skin.begin(), skin.end());
            base = cut;
        }
        double layer_solid = 0;
        for (double r : layer_radii) layer_solid += std::numbers::pi * r * r;

        const double u = layers > 1 ? u1 * (1.0 - double(layer - 1) / double(layers - 1)) : 0.0;
        const double target = height / layers * ((layer - 1) + (1.0 + u));
        previous_target = target;
        previous_fraction = layer_solid / (s.width * (target - base));
        // Drawn at a reduced radius inside the slot, the layer starts about as loose as random
        // placement easily reaches (packing fraction about 0.33) everywhere in it, not only near the lid.
        const double shrink = s.growth_stages > 0 ? s.drop_scale : 1.0;
        std::vector<double> drawn = layer_radii;
        for (double& r : drawn) r *= shrink;
        const std::size_t first_new = p.size();
        double loose = s.growth_stages > 0 ? std::max(target - base, 1e-9) : layer_solid / (s.width * 0.4);
        detail::drop_layer(p, drawn, s.width, base, loose, rng, layer == 1 || s.skin == 0);
        for (std::size_t k = first_new; k < p.size(); ++k) p.r[k] = layer_radii[k - first_new];
        const double top = base + loose;

        const auto scaled = [&](double scale) {
            packing q = p;
            for (std::size_t k = first_new; k < q.size(); ++k) q.r[k] *= scale;
            return q;
        };
        const auto keep_positions = [&](const scene& sim) {
            for (std::size_t k = 0; k < p.size(); ++k) {
                p.x[k] = sim.particles().x[k];
                p.y[k] = sim.particles().y[k];
            }
        };
        const auto relax = [&](scene& sim, int cap) {
            for (int k = 0; k < cap; ++k) {
                sim.step();
                if (k > 100 && k % 50 == 0 && sim.unbalanced_force_ratio() < 1e-3) break;
            }
        };
        {
            scene sim(sim_settings, boundary::rigid_walls::box(0.0, 0.0, s.width, std::max(top, target)), scaled(shrink));
            auto& lid = sim.boundary().walls[2];
            const double travel = std::max(0.0, lid.y0 - target);
            // Discs the lid hits take its speed; with scaled masses an impact at v overlaps by about
            // v sqrt(m / kn), so the lid is capped (an uncapped 11 m/s lid blew up a 24,000-disc layer).
            const double speed = std::min(travel / (double(s.compaction_steps) * sim.dt()), s.max_lid_speed);
            lid.vy = lid.vx = 0;
            lid.vy = -speed;
            // Stops too when a step cannot move the lid: a slot that came out one rounding above
            // its target gave a travel of one ulp, a speed whose step vanished, and no end.
            while (lid.y0 - speed * sim.dt() > target && lid.y0 - speed * sim.dt() < lid.y0) sim.step();
            lid.vy = 0;
            const double shift = target - lid.y0;
            lid.y0 += shift;
            lid.y1 += shift;
            sim.invalidate_contacts();
            relax(sim, s.growth_stages > 0 ? s.relax_steps / 4 : s.relax_steps);
            out.steps += sim.step_count();
            keep_positions(sim);
        }
        // Then the discs grow to full size in the slot, so the layer densifies evenly instead of
        // in front of the lid (which left a loose band at every layer's bottom).
        for (int stage = 1; stage <= s.growth_stages; ++stage) {
            const double scale = shrink + (1.0 - shrink) * double(stage) / double(s.growth_stages);
            scene sim(sim_settings, boundary::rigid_walls::box(0.0, 0.0, s.width, target), scaled(scale));
            relax(sim, stage == s.growth_stages ? s.relax_steps : s.relax_steps / 4);
            out.steps += sim.step_count();
            keep_positions(sim);
        }
        if (progress) progress(layer, layers, out.steps);
    }

    p.box_x0 = 0;
    p.box_y0 = 0;
    p.box_x1 = s.width;
    p.box_y1 = height;
    double solid = 0, rsum = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
        solid += std::numbers::pi * p.r[k] * p.r[k];
        rsum += p.r[k];
    }
    out.mean_radius = rsum / double(p.size());
    out.void_ratio = s.width * height / solid - 1.0;
    out.layer_void_ratios = detail::band_void_ratios(p, s.width, height, layers);
    // Largest overlap, through the reference search (cold path, once).
    std::vector<particle_pair> pairs;
    particle_store<double> store;
    for (std::size_t k = 0; k < p.size(); ++k) store.add(p.x[k], p.y[k], p.r[k], 1.0);
    neighbour::linked_cells::candidates(store, boundary::rigid_walls{}, 0.0, pairs);
    for (const auto& pr : pairs) {
        const double d = std::hypot(p.x[pr.j] - p.x[pr.i], p.y[pr.j] - p.y[pr.i]);
        out.max_overlap = std::max(out.max_overlap, (p.r[pr.i] + p.r[pr.j] - d) / out.mean_radius);
    }
    out.discs = spatially_ordered(p, 2.0 * s.psd.d_max());
    out.under_compaction = u1;
    return out;
}

}  // namespace detail

/// Generates the specimen and, while the layer void ratios differ by more than 1 % of the target,
/// makes it again (same seed) with re-tuned layers. Grown layers (growth_stages > 0) do not
/// compact the ones below, so U_1 has little to act on; their solid shares are tuned instead (the
/// two layers at the platens hold a loose strip each and need more). Layers compacted by the lid
/// alone re-tune U_1 from the trend of void ratio with height (spec section 8).
inline generated_specimen generate_specimen(const generation_settings& s, const generation_progress& progress = {}) {
    s.validate();
    double u1 = s.under_compaction;
    std::vector<double> shares(static_cast<std::size_t>(s.layers), 1.0);
    generated_specimen best = detail::generate_pass(s, u1, shares, progress);
    const auto spread = [](const std::vector<double>& v) {
        const auto [a, b] = std::minmax_element(v.begin(), v.end());
        return *b - *a;
    };
    generated_specimen last = best;
    for (int pass = 0; pass < s.tuning_passes && s.layers > 1; ++pass) {
        const auto& e = last.layer_void_ratios;
        if (spread(e) <= 0.01 * s.void_ratio) break;
        if (s.growth_stages > 0) {
            // A band's solid goes as 1 / (1 + e): scale each share to bring its band to the mean.
            double mean = 0;
            for (double v : e) mean += v / double(e.size());
            double sum = 0;
            for (std::size_t i = 0; i < e.size(); ++i) sum += shares[i] *= (1.0 + e[i]) / (1.0 + mean);
            for (double& w : shares) w *= double(shares.size()) / sum;
        } else {
            // Least-squares slope of e against the layer index; a layer squeezed by a fraction dU of
            // its height loses about (1 + e) dU of void ratio, and U falls linearly from U_1 to 0.
            const double n = double(e.size()), mid = (n - 1) / 2;
            double num = 0, den = 0;
            for (std::size_t i = 0; i < e.size(); ++i) {
                num += (double(i) - mid) * e[i];
                den += (double(i) - mid) * (double(i) - mid);
            }
            const double slope = num / den;
            u1 = std::clamp(u1 + slope * (n - 1) / (1.0 + s.void_ratio), -0.45, 0.95);
        }
        last = detail::generate_pass(s, u1, shares, progress);
        if (spread(last.layer_void_ratios) < spread(best.layer_void_ratios)) best = last;
    }
    return best;
}

}  // namespace mhbs::specimen
