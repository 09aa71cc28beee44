// Micro-benchmarks: the per-contact cost of the contact law kernel, and a full step of a dense
// packing.
//
// Kernel: contact_law::evaluate over a structure-of-arrays block of 100,000 precomputed contact
// kinematics (radii 3.0 to 4.45 mm, overlaps up to 20 um with a third of the rows at a gap, as
// in the neighbour list of a packing at about 1 MPa; shear and rotation increments of a slow
// quasi-static step). Four variants: frictional_law, rolling_law, mh_bonded_law with every row an
// intact bond (Fn_b, Fs_b, M_b well inside the envelope) and with every row broken-bond debris.
// The increments change sign every pass, so histories oscillate and no bond changes state while
// timed (checked after the loop). Reported: items_per_second (contacts/s) and time_per_contact.
//
// Full step: simulation::step() of a dense packing of N discs (N = 6,000 and 24,000; diameters
// 6.0 to 8.9 mm uniform, spec section 8) between rigid walls, frictional and rolling scenes, 1 and
// 2 threads. Reported: items_per_second = particle-steps per second, with the contact rows and
// touching contacts per disc. The packing is made by sequential deposition into the lowest pocket
// (dense_packing below), with 2 um overlaps at the supports, in well under a second.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include <benchmark/benchmark.h>

#include "mhbs/mhbs.hpp"

namespace {

using mhbs::aligned_vector;
using mhbs::contact::contact_kinematics;
using hb = mhbs::contact::hydrate_bond;

struct lcg {
    std::uint64_t s;
    double operator()() {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return double(s >> 11) * (1.0 / 9007199254740992.0);
    }
    double uniform(double lo, double hi) { return lo + (hi - lo) * (*this)(); }
};

constexpr std::size_t kernel_contacts = 100000;

struct kinematics_soa {
    aligned_vector<double> nx, ny, un, r, dus, dtheta;
};

kinematics_soa make_kinematics(std::size_t n) {
    kinematics_soa k;
    for (auto* c : {&k.nx, &k.ny, &k.un, &k.r, &k.dus, &k.dtheta}) c->resize(n);
    lcg g{42};
    for (std::size_t c = 0; c < n; ++c) {
        const double angle = g.uniform(0, 2 * 3.141592653589793);
        k.nx[c] = std::cos(angle);
        k.ny[c] = std::sin(angle);
        const double ri = g.uniform(3.0e-3, 4.45e-3), rj = g.uniform(3.0e-3, 4.45e-3);
        k.r[c] = 2 * ri * rj / (ri + rj);
        k.un[c] = g() < 2.0 / 3.0 ? g.uniform(0.0, 20e-6) : -g.uniform(0.0, 0.5e-3);
        k.dus[c] = g.uniform(-1e-9, 1e-9);
        k.dtheta[c] = g.uniform(-1e-7, 1e-7);
    }
    return k;
}

enum class bond_setup { none, intact, debris };

template <class Law>
struct kernel_fixture {
    typename Law::parameters params{};
    kinematics_soa k = make_kinematics(kernel_contacts);
    std::array<aligned_vector<double>, Law::history_size> history;
    std::array<double*, Law::history_size> h{};
    aligned_vector<double> fn, fs, m;

    explicit kernel_fixture(bond_setup setup) {
        for (std::size_t f = 0; f < Law::history_size; ++f) {
            history[f].assign(kernel_contacts, 0.0);
            h[f] = history[f].data();
        }
        for (auto* c : {&fn, &fs, &m}) c->assign(kernel_contacts, 0.0);
        if constexpr (Law::has_bond) {
            // The first policies (stiff debris, l_b = max(gap, l_min)): the debris rows below need them.
            params.bond = hb::parameters::from(mhbs::hydrate_properties<mhbs::signed_phase>(274, 10e6), 6e-4, 1.0, -1.0,
                                               0.5, mhbs::contact::post_failure::stiff_debris,
                                               mhbs::contact::bond_thickness::constant);
            if (setup != bond_setup::none) form_bonds(setup);
        }
    }

    /// Every row bonded with a load inside the envelope: |Fn_b| <= 0.3 R, |Fs_b| <= 0.2 R_sb(0),
    /// |M_b| <= 0.1 R_rb(0); debris rows carry compression (un_b > 0) so they are never deleted.
    void form_bonds(bond_setup setup) {
        auto* const* hb_cols = h.data() + Law::bond_offset;
        lcg g{7};
        const auto& bp = params.bond;
        for (std::size_t c = 0; c < kernel_contacts; ++c) {
            const double B = bp.beta_b * k.r[c];
            const double R_tb = B * bp.sigma_t, R_cb = B * bp.sigma_c;
            const double fn_target = setup == bond_setup::debris ? g.uniform(0.05, 0.3) * R_cb
                                                                 : g.uniform(-0.3 * R_tb, 0.3 * R_cb);
            // Form at u_n0 chosen so that the current u_n gives fn_target: kn_b depends on u_n0
            // through l_b = max(-u_n0, l_min); iterate once from the l_min guess.
            double un0 = k.un[c] - fn_target * bp.l_min / (B * bp.E);
            if (-un0 > bp.l_min) un0 = k.un[c] - fn_target * (-un0) / (B * bp.E);
            const contact_kinematics<double> at_formation{k.nx[c], k.ny[c], un0, k.r[c], 0, 0};
            hb::form(bp, at_formation, hb_cols, c);
            const double R_sb = mhbs::bond_shear_resistance<double>(0.0, R_tb, R_cb, bp.mu_b, bp.envelope.g_s,
                                                               bp.envelope.f_s);
            const double R_rb = mhbs::bond_rolling_resistance<double>(0.0, R_tb, R_cb, B, bp.envelope.g_r,
                                                                 bp.envelope.f_r);
            const double fn_now = hb_cols[hb::kn][c] * (k.un[c] - un0);
            if (setup == bond_setup::debris) {
                hb_cols[hb::state][c] = double(mhbs::contact::bond_state::debris);
                hb_cols[hb::fs][c] = g.uniform(-0.4, 0.4) * bp.mu_b * fn_now;
                hb_cols[hb::m][c] = g.uniform(-0.4, 0.4) * fn_now * B / 6;
                hb_cols[hb::mode][c] = double(mhbs::contact::bond_failure::compression);
            } else {
                hb_cols[hb::fs][c] = g.uniform(-0.2, 0.2) * R_sb;
                hb_cols[hb::m][c] = g.uniform(-0.1, 0.1) * R_rb;
            }
        }
    }

    [[nodiscard]] std::size_t count_state(double st) const {
        if constexpr (Law::has_bond) {
            const auto& col = history[Law::bond_offset + hb::state];
            return std::size_t(std::count(col.begin(), col.begin() + std::ptrdiff_t(kernel_contacts), st));
        }
        return 0;
    }
};

template <class Law>
void bm_kernel(benchmark::State& state, bond_setup setup) {
    kernel_fixture<Law> f(setup);
    const double expected_state = setup == bond_setup::intact ? 1.0 : setup == bond_setup::debris ? 2.0 : 0.0;
    const std::size_t bonded_before = f.count_state(expected_state);
    const std::size_t n = kernel_contacts;
    double sign = 1.0;
    for (auto _ : state) {
        const double* nx = f.k.nx.data();
        const double* ny = f.k.ny.data();
        const double* un = f.k.un.data();
        const double* rc = f.k.r.data();
        const double* dus = f.k.dus.data();
        const double* dth = f.k.dtheta.data();
        double* fn = f.fn.data();
        double* fs = f.fs.data();
        double* m = f.m.data();
        for (std::size_t c = 0; c < n; ++c) {
            const contact_kinematics<double> kin{nx[c], ny[c], un[c], rc[c], sign * dus[c], sign * dth[c]};
            const auto out = Law::evaluate(f.params, kin, f.h.data(), c);
            fn[c] = out.fn;
            fs[c] = out.fs;
            m[c] = out.m;
        }
        sign = -sign;
        benchmark::DoNotOptimize(f.fn.data());
        benchmark::ClobberMemory();
    }
    if constexpr (Law::has_bond) {
        if (f.count_state(expected_state) != bonded_before) state.SkipWithError("bond states changed while timed");
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(n));
    // Seconds per contact (an inverted rate), printed with an SI prefix, e.g. "4.2ns".
    state.counters["time_per_contact"] =
        benchmark::Counter(double(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void bm_kernel_frictional(benchmark::State& s) { bm_kernel<mhbs::contact::frictional_law>(s, bond_setup::none); }
void bm_kernel_rolling(benchmark::State& s) { bm_kernel<mhbs::contact::rolling_law>(s, bond_setup::none); }
void bm_kernel_bonded_intact(benchmark::State& s) { bm_kernel<mhbs::contact::mh_bonded_law>(s, bond_setup::intact); }
void bm_kernel_bonded_debris(benchmark::State& s) { bm_kernel<mhbs::contact::mh_bonded_law>(s, bond_setup::debris); }

BENCHMARK(bm_kernel_frictional);
BENCHMARK(bm_kernel_rolling);
BENCHMARK(bm_kernel_bonded_intact);
BENCHMARK(bm_kernel_bonded_debris);

// --- full step ----------------------------------------------------------------------------------

/// Sequential deposition of n discs (diameters 6.0 to 8.9 mm) between a floor and two side walls,
/// box aspect about 1:2: each disc is dropped at a random x and put into the lowest pocket within
/// two diameters of it where it rests on two discs (or a disc and the floor or a wall), with a 2 um
/// overlap at each support. Deterministic; about 0.1 s for 24,000 discs.
mhbs::packing dense_packing(std::size_t n) {
    constexpr double r_lo = 3.0e-3, r_hi = 4.45e-3, overlap = 2e-6;
    // Mean disc area pi E[r^2]; a solid fraction of about 0.8 and H = 2 W give the width.
    const double mean_r2 = (r_lo * r_lo + r_lo * r_hi + r_hi * r_hi) / 3.0;
    const double width = std::sqrt(double(n) * 3.141592653589793 * mean_r2 / 0.8 / 2.0);
    const double bucket = 2 * r_hi;
    const std::size_t buckets = std::size_t(width / bucket) + 1;
    std::vector<std::vector<std::uint32_t>> column(buckets);  // discs by x bucket, in placing order
    std::vector<std::vector<std::uint32_t>> cells;             // grid of bucket x bucket cells, row-major
    const auto cell = [&](std::size_t bx, std::size_t by) -> std::vector<std::uint32_t>& {
        if (cells.size() <= (by + 1) * buckets) cells.resize((by + 2) * buckets);
        return cells[by * buckets + bx];
    };
    mhbs::packing p;
    lcg g{2024};
    std::vector<std::uint32_t> near;
    const auto bucket_of = [&](double x) { return std::min(buckets - 1, std::size_t(std::max(0.0, x) / bucket)); };
    while (p.size() < n) {
        const double r = g.uniform(r_lo, r_hi);
        const double x0 = g.uniform(r, width - r), window = 2 * bucket;
        near.clear();
        for (std::size_t b = bucket_of(x0 - window - 2 * r_hi); b <= bucket_of(x0 + window + 2 * r_hi); ++b) {
            const auto& col = column[b];
            for (std::size_t e = col.size() > 24 ? col.size() - 24 : 0; e < col.size(); ++e) near.push_back(col[e]);
        }
        double best_x = x0, best_y = 1e300;
        const auto consider = [&](double x, double y) {
            if (!(y < best_y) || std::abs(x - x0) > window || x < r || x > width - r || y < r) return;
            const std::size_t bx = bucket_of(x), by = std::size_t(y / bucket);
            for (std::size_t cy = by > 0 ? by - 1 : 0; cy <= by + 1; ++cy)
                for (std::size_t cx = bx > 0 ? bx - 1 : 0; cx <= std::min(buckets - 1, bx + 1); ++cx)
                    for (const std::uint32_t q : cell(cx, cy)) {
                        const double reach = r + p.r[q] - overlap * 1.001;
                        const double dx = x - p.x[q], dy = y - p.y[q];
                        if (dx * dx + dy * dy < reach * reach) return;
                    }
            best_x = x;
            best_y = y;
        };
        consider(x0, r);  // on the floor
        for (std::size_t a = 0; a < near.size(); ++a) {
            const std::uint32_t qa = near[a];
            const double ra = r + p.r[qa] - overlap, xa = p.x[qa], ya = p.y[qa];
            if (ra > std::abs(ya - r)) {  // floor and disc a
                const double h = std::sqrt(ra * ra - (ya - r) * (ya - r));
                consider(xa - h, r);
                consider(xa + h, r);
            }
            for (const double xw : {r, width - r})  // side wall and disc a
                if (ra > std::abs(xa - xw)) consider(xw, ya + std::sqrt(ra * ra - (xa - xw) * (xa - xw)));
            for (std::size_t b = a + 1; b < near.size(); ++b) {  // discs a and b
                const std::uint32_t qb = near[b];
                const double rb = r + p.r[qb] - overlap, dx = p.x[qb] - xa, dy = p.y[qb] - ya;
                const double d2 = dx * dx + dy * dy, d = std::sqrt(d2);
                if (d >= ra + rb || d <= std::abs(ra - rb)) continue;
                const double along = (ra * ra - rb * rb + d2) / (2 * d), h = std::sqrt(ra * ra - along * along);
                const double mx = xa + along * dx / d, my = ya + along * dy / d;
                consider(mx - h * dy / d, my + h * dx / d);
                consider(mx + h * dy / d, my - h * dx / d);
            }
        }
        if (best_y == 1e300) {  // no pocket in the window: on top of everything near x0
            best_y = r;
            for (const std::uint32_t q : near) best_y = std::max(best_y, p.y[q] + p.r[q] + r);
        }
        column[bucket_of(best_x)].push_back(std::uint32_t(p.size()));
        cell(bucket_of(best_x), std::size_t(best_y / bucket)).push_back(std::uint32_t(p.size()));
        p.add(best_x, best_y, r);
    }
    double top = 0;
    for (std::size_t k = 0; k < p.size(); ++k) top = std::max(top, p.y[k] + p.r[k]);
    p.box_x0 = 0;
    p.box_y0 = 0;
    p.box_x1 = width;
    p.box_y1 = top;
    return p;
}

const mhbs::packing& cached_packing(std::size_t n) {
    static std::map<std::size_t, mhbs::packing> cache;
    auto it = cache.find(n);
    if (it == cache.end()) it = cache.emplace(n, dense_packing(n)).first;
    return it->second;
}

template <class Scene>
void bm_full_step(benchmark::State& state) {
    const auto n = std::size_t(state.range(0));
    const auto& discs = cached_packing(n);
    typename Scene::settings s;
    s.threads = int(state.range(1));
    Scene sim(s, mhbs::boundary::rigid_walls::box(discs.box_x0, discs.box_y0, discs.box_x1, discs.box_y1), discs);
    sim.run(50);  // let the first rebuilds and the initial overlaps settle
    std::size_t touching = 0;
    for (std::size_t c = 0; c < sim.contacts().size(); ++c) touching += sim.contacts().fn[c] > 0;
    for (auto _ : state) sim.step();
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(n));
    state.counters["rows_per_disc"] = double(sim.contacts().size()) / double(n);
    state.counters["touching_per_disc"] = 2.0 * double(touching) / double(n);
    state.counters["rebuilds"] = double(sim.rebuild_count());
    double solid = 0;
    for (std::size_t k = 0; k < n; ++k) solid += 3.141592653589793 * discs.r[k] * discs.r[k];
    state.counters["solid_fraction"] = solid / ((discs.box_x1 - discs.box_x0) * (discs.box_y1 - discs.box_y0));
}

void full_step_args(benchmark::internal::Benchmark* b) {
    for (long n : {6000L, 24000L})
        for (long t : {1L, 2L}) b->Args({n, t});
    b->ArgNames({"discs", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK_TEMPLATE(bm_full_step, mhbs::frictional_scene<double>)->Apply(full_step_args);
BENCHMARK_TEMPLATE(bm_full_step, mhbs::rolling_scene<double>)->Apply(full_step_args);

}  // namespace

BENCHMARK_MAIN();
