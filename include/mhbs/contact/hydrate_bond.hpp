// The MH bond part of the contact law (spec sections 3 and 4; Eq. 2, 5, 6, 8, 9).
//
// A bond lives in the contact store's history columns of its pair, so it is carried across
// neighbour rebuilds like any history and costs nothing in a scene without this part. The kernel
// runs in two passes: a branch-free one over every row (the intact and debris laws are both
// evaluated and the state selects, so the contact loop vectorises), then Eq. 9's log and pow only
// for the few bonds whose trial forces leave an inner ellipse (from a log- and pow-free lower bound
// of the envelope). Envelope resistances are compared without division
// (Fs^2 R_rb^2 + M^2 R_sb^2 >= R_sb^2 R_rb^2), so a vanishing resistance at Fn_b -> -R_tb cannot
// produce 0/0.
//
// What a failed bond carries and how thick a bond is are run-time policies (bond_policies.hpp),
// loop-invariant in the kernel.
//
// Sign convention (spec section 1): stored forces are what disc i receives; Fn_b > 0 compression.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "mhbs/contact/bond_log.hpp"
#include "mhbs/contact/bond_policies.hpp"
#include "mhbs/contact/bond_state.hpp"
#include "mhbs/contact/contact_law.hpp"
#include "mhbs/contact/history_column.hpp"
#include "mhbs/contact/kinematics.hpp"
#include "mhbs/contact/result.hpp"
#include "mhbs/core/error.hpp"
#include "mhbs/hydrate/envelope.hpp"
#include "mhbs/hydrate/properties.hpp"

namespace mhbs::contact {

struct hydrate_bond {
    static constexpr bool enabled = true;

    // History columns, one SoA slice each (history_column.hpp).
    enum column : std::size_t {
        state = 0,   // bond_state
        un0,         // u_n at formation (negative across a gap), Eq. 5d
        kn,          // kn_b = B E / l_b, Eq. 6a
        width,       // B = beta_b r, Eq. 6
        fs,          // Fs_b, Eq. 5b
        m,           // M_b, Eq. 5c
        mode,        // bond_failure once failed
        event,       // bond_step_event of the current step
        count
    };
    static constexpr std::array<history_column, count> columns{{{"bond_state", column_type::code},
                                                                {"un0", column_type::real},
                                                                {"kn_b", column_type::real},
                                                                {"width_b", column_type::real},
                                                                {"fs_b", column_type::real},
                                                                {"m_b", column_type::real},
                                                                {"failure_mode", column_type::code},
                                                                {"step_event", column_type::code}}};
    static constexpr std::size_t history_size = count;

    /// The failure-log policy of this bond law.
    using failure_log = bond_log;

    struct parameters {
        double E = 0.0;        // bond modulus (Pa), Eq. 11a
        double sigma_c = 0.0;  // compressive strength (Pa), Eq. 11b
        double sigma_t = 0.0;  // tensile strength (Pa), Eq. 11c
        double mu_b = 0.5;     // bond friction, residual and Eq. 9c
        double beta_b = 1.0;   // bond width coefficient, Table 3
        double l_cr = 6.0e-4;  // critical bonding distance (m), Table 3
        double l_min = 6.0e-5; // smallest bond thickness (m) of the `constant` thickness policy
        envelope_parameters envelope = envelope_parameters_from_lcr(6.0e-4);
        // Defaults from the calibration study (docs/calibration.md): the spec named eq5a first, but
        // under it the bonded peak stays 1.27x the unbonded one at 1 MPa and falls below it at 2 MPa.
        post_failure after = post_failure::stiff_debris;
        bond_thickness thickness = bond_thickness::bridge;

        /// Bond parameters for a hydrate state; l_min < 0 picks 0.1 l_cr (used by `constant` only).
        static parameters from(const mh_properties& hydrate, double l_cr = 6.0e-4, double beta_b = 1.0,
                               double l_min = -1.0, double mu_b = 0.5, post_failure after = post_failure::stiff_debris,
                               bond_thickness thickness = bond_thickness::bridge) {
            parameters p;
            p.E = hydrate.E;
            p.sigma_c = hydrate.sigma_c;
            p.sigma_t = hydrate.sigma_t;
            p.l_cr = l_cr;
            p.beta_b = beta_b;
            p.l_min = l_min < 0 ? 0.1 * l_cr : l_min;
            p.mu_b = mu_b;
            p.after = after;
            p.thickness = thickness;
            p.envelope = envelope_parameters_from_lcr(l_cr);
            p.validate();
            return p;
        }

        void validate() const {
            require_non_negative("bond.E", E);
            require_non_negative("bond.sigma_c", sigma_c);
            require_non_negative("bond.sigma_t", sigma_t);
            require_non_negative("bond.mu_b", mu_b);
            require_in_open("bond.beta_b", beta_b, 0.0, 2.0);
            check_lcr(l_cr);
            require_in_open_closed("bond.l_min", l_min, 0.0, l_cr, " m (0 < l_min <= l_cr)");
            if (int(after) > 2) throw invalid_parameter("bond.after", double(int(after)), "eq5a, residual_caps or stiff_debris");
            if (int(thickness) > 2)
                throw invalid_parameter("bond.thickness", double(int(thickness)), "bridge, constant or gap_plus_bridge");
            // The envelope shape is a function of l_cr (Eq. 10): a hand-set l_cr must come with it.
            const auto fit = envelope_parameters_from_lcr(l_cr);
            if (std::abs(fit.f_s - envelope.f_s) > 1e-12 || std::abs(fit.g_s - envelope.g_s) > 1e-12 ||
                std::abs(fit.f_r - envelope.f_r) > 1e-12 || std::abs(fit.g_r - envelope.g_r) > 1e-12)
                throw invalid_parameter("bond.envelope", fmt::format("does not match l_cr = {} m (Eq. 10); build the "
                                                                     "parameters with hydrate_bond::parameters::from()",
                                                                     l_cr));
        }
    };

    /// How far past touching a pair can bond: l_cr (spec section 3).
    static double reach(const parameters& p) noexcept { return p.l_cr; }

    /// Bond thickness l_b at formation (spec section 3 policies); r is the pair's common radius.
    static double thickness(const parameters& p, double un_at_formation, double r) noexcept {
        const double gap = std::max(0.0, -un_at_formation);
        switch (p.thickness) {
            case bond_thickness::constant: return std::max(gap, p.l_min);
            case bond_thickness::gap_plus_bridge: return gap + bridge_thickness(r, p.beta_b);
            case bond_thickness::bridge: break;
        }
        return std::max(gap, bridge_thickness(r, p.beta_b));
    }

    /// Forms a bond on row c when the gap is below l_cr (touching pairs included) and the hydrate
    /// has stiffness. Returns whether it did. A row that holds or held a bond is left alone: bonds
    /// form once (spec section 3), so forming again neither resets an intact bond's u_n0 nor heals
    /// debris or a failed bond whose row survived.
    template <class S>
    static bool form(const parameters& p, const contact_kinematics<S>& k, S* const* h, std::size_t c) noexcept {
        if (h[state][c] != S(0) || h[mode][c] != S(0)) return false;
        // No hydrate (L <= 0) or no strength (the density term of Eq. 11 can vanish): no bond.
        if (!(p.E > 0.0) || !(p.sigma_c > 0.0) || !(-double(k.un) < p.l_cr)) return false;
        const double b = p.beta_b * double(k.r_common);
        h[state][c] = code_value<S>(bond_state::intact);
        h[un0][c] = k.un;
        h[width][c] = S(b);
        h[kn][c] = S(b * p.E / thickness(p, double(k.un), double(k.r_common)));
        h[fs][c] = S(0);
        h[m][c] = S(0);
        h[mode][c] = S(0);
        return true;
    }

    /// This part splits its work into a vectorisable pass and a rare exact pass (pending rows).
    static constexpr bool deferred = true;

    /// Exact bond force and history update of row c (pass 1, then pass 2 if marked).
    template <class S>
    static contact_force<S> apply(const parameters& p, const contact_kinematics<S>& k, S* const* h,
                                  std::size_t c) noexcept {
        const contact_force<S> f = apply_deferred(p, k, h, c);
        if (pending(h, c)) return resolve(p, k, h, c);
        return f;
    }

    /// Pass 1, branch-free so the contact loop vectorises: Eq. 5-8 for every row (rows without a
    /// bond give zero through the selects), except Eq. 9's log and pow. A bond whose trial forces
    /// are not surely inside the envelope is stored as holding (trial shear force and moment in
    /// history), marked pending, and contributes no force until resolve() adds it.
    template <class S>
    static contact_force<S> apply_deferred(const parameters& p, const contact_kinematics<S>& k, S* const* h,
                                           std::size_t c) noexcept {
        const S st = h[state][c];
        const bool intact = st == code_value<S>(bond_state::intact);
        const bool debris = st == code_value<S>(bond_state::debris);
        const bool roughened = st == code_value<S>(bond_state::roughened);
        const S kn_b = h[kn][c];
        const S ks_b = kn_b / S(1.5);                 // Eq. 6b
        const S b = h[width][c];
        const S km_b = kn_b * b * b / S(12);          // Eq. 6c
        const S un_b = k.un - h[un0][c];              // Eq. 5d
        const S fn_trial = kn_b * un_b;               // Eq. 5a
        const S fs_trial = h[fs][c] + ks_b * k.dus;   // Eq. 5b
        const S m_trial = h[m][c] - km_b * k.dtheta;  // Eq. 5c

        // Eq. 8 on the intact bond's trial forces.
        const S r_tb = b * S(p.sigma_t), r_cb = b * S(p.sigma_c);
        const bool fails_tension = fn_trial < -r_tb;
        const bool fails_compression = fn_trial > r_cb;
        // Inside the ellipse of envelope_shape_lower_bound() the bond surely holds; outside it
        // resolve() evaluates Eq. 9. The bound was x alone, 2.5 times below the shape at x = 0.5:
        // in a sheared 24,000-disc specimen resolve()'s log and pow were then 13-16 % of the step.
        const S span = r_cb + r_tb;
        const S x = span > S(0) ? (fn_trial + r_tb) / span : S(0);
        const S rs_lo = S(p.mu_b) * r_cb * envelope_shape_lower_bound(x, S(p.envelope.g_s), S(p.envelope.f_s));
        const S rr_lo = b * r_cb * envelope_shape_lower_bound(x, S(p.envelope.g_r), S(p.envelope.f_r)) / S(6);
        const S rs_lo2 = rs_lo * rs_lo, rr_lo2 = rr_lo * rr_lo;
        const bool surely_holds = fs_trial * fs_trial * rr_lo2 + m_trial * m_trial * rs_lo2 < rs_lo2 * rr_lo2;
        // Bitwise & and | on the bools: && and || become selects GCC 12 cannot vectorise here.
        const bool failed = intact & (fails_tension | fails_compression);
        const bool is_pending = intact & !failed & !surely_holds;
        const S failure = fails_tension ? code_value<S>(bond_failure::tension) : code_value<S>(bond_failure::compression);
        const bool holds = intact & !failed;

        // After failure (spec section 4); the policy is the same for every row.
        const bool stiff = p.after == post_failure::stiff_debris;
        const bool rough = p.after == post_failure::residual_caps;
        // stiff_debris: a strut in compression, deleted after a tension failure or once un_b <= 0.
        const bool residual = stiff & (debris | failed);
        const bool deleted = (failed & fails_tension) | !(un_b > S(0));
        const bool carries_debris = residual & !deleted;
        // residual_caps: a failed bond marks its contact while the discs touch (u_n >= 0).
        const bool stays_rough = rough & (roughened | failed) & (k.un >= S(0));
        const contact_force<S> rest = debris_force(p, b, fn_trial, fs_trial, m_trial);

        h[mode][c] = failed ? failure : h[mode][c];
        h[event][c] = failed ? code_value<S>(bond_step_event::failed)
                             : (is_pending ? code_value<S>(bond_step_event::pending) : S(0));
        h[state][c] = holds ? code_value<S>(bond_state::intact)
                            : (carries_debris ? code_value<S>(bond_state::debris)
                                              : (stays_rough ? code_value<S>(bond_state::roughened) : S(0)));
        const S f_fn = holds ? fn_trial : (carries_debris ? rest.fn : S(0));
        const S f_fs = holds ? fs_trial : (carries_debris ? rest.fs : S(0));
        const S f_m = holds ? m_trial : (carries_debris ? rest.m : S(0));
        h[fs][c] = f_fs;
        h[m][c] = f_m;
        return {is_pending ? S(0) : f_fn, is_pending ? S(0) : f_fs, is_pending ? S(0) : f_m};
    }

    /// stiff_debris after failure: compression only, residual friction and moment caps.
    template <class S>
    static contact_force<S> debris_force(const parameters& p, S b, S fn_trial, S fs_trial, S m_trial) noexcept {
        const S fn = std::max(S(0), fn_trial);
        const S m_cap = fn * b / S(6);
        return {fn, std::clamp(fs_trial, -S(p.mu_b) * fn, S(p.mu_b) * fn), std::clamp(m_trial, -m_cap, m_cap)};
    }

    template <class S>
    [[nodiscard]] static bool pending(const S* const* h, std::size_t c) noexcept {
        return h[event][c] == code_value<S>(bond_step_event::pending);
    }

    /// Pass 2 for a pending row (after apply_deferred on the same step): Eq. 9 decides whether the
    /// intact bond fails in shear; returns the bond's force, to be added to the row's.
    template <class S>
    static contact_force<S> resolve(const parameters& p, const contact_kinematics<S>& k, S* const* h,
                                    std::size_t c) noexcept {
        const S b = h[width][c];
        const S un_b = k.un - h[un0][c];
        const S fn_trial = h[kn][c] * un_b;
        const S fs_trial = h[fs][c], m_trial = h[m][c];  // pass 1 stored the trial values
        const S r_tb = b * S(p.sigma_t), r_cb = b * S(p.sigma_c);
        const S fn_env = std::clamp(fn_trial, -r_tb, r_cb);
        const S r_sb = ::mhbs::bond_shear_resistance<S>(fn_env, r_tb, r_cb, S(p.mu_b), S(p.envelope.g_s), S(p.envelope.f_s));
        const S r_rb = ::mhbs::bond_rolling_resistance<S>(fn_env, r_tb, r_cb, b, S(p.envelope.g_r), S(p.envelope.f_r));
        const S rs2 = r_sb * r_sb, rr2 = r_rb * r_rb;
        if (!(fs_trial * fs_trial * rr2 + m_trial * m_trial * rs2 >= rs2 * rr2)) {
            h[event][c] = code_value<S>(bond_step_event::none);
            return {fn_trial, fs_trial, m_trial};
        }
        const bond_failure failure = fn_trial < S(0) ? bond_failure::shear_tension : bond_failure::shear_compression;
        h[mode][c] = code_value<S>(failure);
        h[event][c] = code_value<S>(bond_step_event::failed);
        contact_force<S> f{S(0), S(0), S(0)};
        S next = S(0);  // eq5a: the bond part is gone
        if (p.after == post_failure::stiff_debris && un_b > S(0)) {
            f = debris_force(p, b, fn_trial, fs_trial, m_trial);
            next = code_value<S>(bond_state::debris);
        } else if (p.after == post_failure::residual_caps && k.un >= S(0)) {
            next = code_value<S>(bond_state::roughened);
        }
        h[state][c] = next;
        h[fs][c] = f.fs;
        h[m][c] = f.m;
        return f;
    }

    /// Stiffness of an intact or debris bond (Eq. 6), for the time-step guard. A roughened contact
    /// changes only the particle part's caps, not its stiffness.
    template <class S>
    static contact_stiffness stiffness(const parameters&, const S* const* h, std::size_t c) noexcept {
        const auto st = code_of<bond_state>(h[state][c]);
        if (st != bond_state::intact && st != bond_state::debris) return {};
        const double kn_b = h[kn][c], b = h[width][c];
        return {kn_b, kn_b / 1.5, kn_b * b * b / 12.0};
    }

    /// residual_caps: the particle part of this row caps with mu_b and beta_b (spec section 4).
    static constexpr bool adjusts_particle_caps = true;
    template <class S>
    [[nodiscard]] static bool roughened(const S* const* h, std::size_t c) noexcept {
        return h[state][c] == code_value<S>(bond_state::roughened);
    }

    /// Moves this step's failures into the log, in row order (deterministic), and clears their mark.
    template <class S>
    static void log_failures(failure_log& log, S* const* h, const std::uint32_t* i, const std::uint32_t* j,
                             std::size_t begin, std::size_t end, std::int64_t step, double time) {
        S* ev = h[event];
        for (std::size_t k = begin; k < end; ++k) {
            if (!(ev[k] == code_value<S>(bond_step_event::failed))) continue;
            ev[k] = code_value<S>(bond_step_event::none);
            log.record(i[k], j[k], code_of<bond_failure>(h[mode][k]), step, time);
        }
    }

    /// Bonds of rows [begin, end) that failed this step, counted branch-free (it vectorises), so a
    /// step without a failure skips the logging scan.
    template <class S>
    [[nodiscard]] static std::size_t count_failed(const S* const* h, std::size_t begin, std::size_t end) noexcept {
        const S* ev = h[event];
        const S failed = code_value<S>(bond_step_event::failed);
        std::size_t n = 0;
        for (std::size_t k = begin; k < end; ++k) n += ev[k] == failed;
        return n;
    }

    /// A bond row as typed values, for measurement and output.
    struct view {
        bond_state state = bond_state::none;
        bond_failure mode = bond_failure::none;
        double un0 = 0, kn = 0, width = 0;
    };
    template <class S>
    [[nodiscard]] static view view_of(const S* const* h, std::size_t c) noexcept {
        return {code_of<bond_state>(h[state][c]), code_of<bond_failure>(h[mode][c]), double(h[un0][c]),
                double(h[kn][c]), double(h[width][c])};
    }

    template <class S>
    [[nodiscard]] static std::size_t count_intact(const S* const* h, std::size_t rows) noexcept {
        std::size_t n = 0;
        for (std::size_t k = 0; k < rows; ++k) n += h[state][k] == code_value<S>(bond_state::intact);
        return n;
    }

    /// A pair with an intact bond or debris keeps its row whatever the distance.
    template <class S>
    static bool keeps_alive(const S* const* h, std::size_t c) noexcept {
        return h[state][c] != S(0);
    }
};

/// The MH-bonded law: linear + Coulomb + rolling particle part, plus the hydrate bond (Eq. 2).
using mh_bonded_law = contact_law<linear_coulomb, rolling_resistance, hydrate_bond>;

}  // namespace mhbs::contact
