// Composer of a contact law from its parts (spec Eq. 2: total = particle part + bond part).
//
// The parts are fixed at compile time. Each declares its history columns (history_column.hpp);
// the composer hands each part its own slice of the contact store's columns, and `if constexpr`
// removes an empty part's code entirely. Everything the engine asks of a law goes through this
// composer (the ContactLaw concept lists it), so the engine never names a part's column. Kinematics come in by const reference and each part
// returns a small result: no shared mutable state between parts.
#pragma once

#include <cstddef>
#include <cstdint>

#include "mhbs/contact/concepts.hpp"
#include "mhbs/contact/history_column.hpp"
#include "mhbs/contact/kinematics.hpp"
#include "mhbs/contact/linear_coulomb.hpp"
#include "mhbs/contact/no_bond.hpp"
#include "mhbs/contact/result.hpp"
#include "mhbs/contact/rolling_resistance.hpp"

namespace mhbs::contact {

namespace detail {
struct no_failure_log {};
template <class Bond>
struct failure_log_of {
    using type = no_failure_log;
};
template <class Bond>
    requires requires { typename Bond::failure_log; }
struct failure_log_of<Bond> {
    using type = typename Bond::failure_log;
};
}  // namespace detail

template <ParticlePart Particle, RollingPart Rolling = no_rolling, BondPart Bond = no_bond>
struct contact_law {
    using particle_part = Particle;
    using rolling_part = Rolling;
    using bond_part = Bond;

    static constexpr bool has_rolling = Rolling::enabled;
    static constexpr bool has_bond = Bond::enabled;
    static constexpr std::size_t rolling_offset = Particle::history_size;
    static constexpr std::size_t bond_offset = rolling_offset + Rolling::history_size;
    static constexpr std::size_t history_size = bond_offset + Bond::history_size;
    static_assert(has_rolling == (Rolling::history_size > 0),
                  "a rolling part keeps its moment in history; an empty one has none");
    static constexpr auto columns = concat_columns(Particle::columns, Rolling::columns, Bond::columns);
    static_assert(columns.size() == history_size, "every history column is declared");

    /// The failure log of the bond part, or an empty one.
    using failure_log = typename detail::failure_log_of<Bond>::type;

    struct parameters {
        typename Particle::parameters particle{};
        [[no_unique_address]] typename Rolling::parameters rolling{};
        [[no_unique_address]] typename Bond::parameters bond{};

        void validate() const {
            particle.validate();
            rolling.validate();
            bond.validate();
        }
    };

    /// h: history_size column pointers; c: the contact's row.
    template <class S>
    static contact_force<S> evaluate(const parameters& p, const contact_kinematics<S>& k, S* const* h,
                                     std::size_t c) noexcept {
        contact_force<S> f = particle_and_rolling(p, k, h, c);
        if constexpr (has_bond) add(f, Bond::apply(p.bond, k, h + bond_offset, c));
        return f;
    }

    /// A bond part that splits its work into a vectorisable pass and a rare exact pass.
    static constexpr bool has_deferred_bond = requires { requires Bond::deferred; };

    /// Pass 1 of evaluate() for a deferred bond: the same force, except that a row left pending
    /// (Bond::pending) lacks its bond part until resolve() returns it.
    template <class S>
    static contact_force<S> evaluate_deferred(const parameters& p, const contact_kinematics<S>& k, S* const* h,
                                              std::size_t c) noexcept {
        contact_force<S> f = particle_and_rolling(p, k, h, c);
        add(f, Bond::apply_deferred(p.bond, k, h + bond_offset, c));
        return f;
    }

    template <class S>
    static bool pending(const S* const* h, std::size_t c) noexcept {
        return Bond::pending(h + bond_offset, c);
    }

    /// Pass 2 for a pending row: the bond part to add to the row's force.
    template <class S>
    static contact_force<S> resolve(const parameters& p, const contact_kinematics<S>& k, S* const* h,
                                    std::size_t c) noexcept {
        return Bond::resolve(p.bond, k, h + bond_offset, c);
    }

    /// Stiffness the contact presents now: the particle part while touching, plus an active bond.
    template <class S>
    static contact_stiffness stiffness(const parameters& p, const contact_kinematics<S>& k,
                                       const S* const* h, std::size_t c) noexcept {
        contact_stiffness s;
        if (k.un >= S(0)) {
            s.kn = p.particle.kn;
            s.ks = p.particle.ks;
            if constexpr (has_rolling) s.km = Rolling::stiffness(p.rolling, p.particle.kn, double(k.r_common));
        }
        if constexpr (has_bond) {
            const auto b = Bond::stiffness(p.bond, h + bond_offset, c);
            s.kn += b.kn;
            s.ks += b.ks;
            s.km += b.km;
        }
        return s;
    }

    /// A pair whose history must survive even when the discs move out of the search range.
    template <class S>
    static bool keeps_alive(const S* const* h, std::size_t c) noexcept {
        if constexpr (has_bond) return Bond::keeps_alive(h + bond_offset, c);
        else return false;
    }

    /// How far past touching a pair's history reaches (the bond part's bonding distance).
    static double reach(const parameters& p) noexcept {
        if constexpr (has_bond) return Bond::reach(p.bond);
        else return 0.0;
    }

    /// The one contact every disc is assumed to have for the time-step bound (spec section 6):
    /// the particle part, plus rolling at the disc's radius r.
    static contact_stiffness single_contact_stiffness(const parameters& p, double r) noexcept {
        contact_stiffness s{p.particle.kn, p.particle.ks, 0.0};
        if constexpr (has_rolling) s.km = Rolling::stiffness(p.rolling, p.particle.kn, r);
        return s;
    }

    // --- bond part (scenes with one) ----------------------------------------------------------

    /// Forms a bond on row c where the part's rule allows; returns whether it did.
    template <class S>
    static bool form(const parameters& p, const contact_kinematics<S>& k, S* const* h, std::size_t c) noexcept
        requires(has_bond)
    {
        return Bond::form(p.bond, k, h + bond_offset, c);
    }

    template <class S>
    static void log_failures(failure_log& log, S* const* h, const std::uint32_t* i, const std::uint32_t* j,
                             std::size_t begin, std::size_t end, std::int64_t step, double time)
        requires(has_bond)
    {
        Bond::log_failures(log, h + bond_offset, i, j, begin, end, step, time);
    }

    template <class S>
    static std::size_t count_failed(const S* const* h, std::size_t begin, std::size_t end) noexcept
        requires(has_bond)
    {
        return Bond::count_failed(h + bond_offset, begin, end);
    }

    template <class S>
    static std::size_t count_intact(const S* const* h, std::size_t rows) noexcept
        requires(has_bond)
    {
        return Bond::count_intact(h + bond_offset, rows);
    }

    /// Row c's bond as typed values.
    template <class S>
    static auto bond_at(const S* const* h, std::size_t c) noexcept
        requires(has_bond)
    {
        return Bond::view_of(h + bond_offset, c);
    }

private:
    /// A bond part that can hand a failed bond's residual coefficients to the particle caps.
    static constexpr bool bond_adjusts_caps = requires { Bond::adjusts_particle_caps; };

    template <class S>
    static contact_force<S> particle_and_rolling(const parameters& p, const contact_kinematics<S>& k, S* const* h,
                                                 std::size_t c) noexcept {
        if constexpr (bond_adjusts_caps) {
            // State from the previous step: a bond that fails now roughens its contact from the next.
            const bool rough = Bond::roughened(h + bond_offset, c);
            const S mu = rough ? S(p.bond.mu_b) : S(p.particle.mu);
            const auto part = Particle::apply(p.particle, k, h[0][c], mu);
            contact_force<S> f{part.fn, part.fs, S(0)};
            if constexpr (has_rolling) {
                const S beta = rough ? S(p.bond.beta_b) : S(p.rolling.beta);
                f.m = Rolling::apply(p.rolling, k, S(p.particle.kn), part.fn, h[rolling_offset][c], beta);
            }
            return f;
        } else {
            const auto part = Particle::apply(p.particle, k, h[0][c]);
            contact_force<S> f{part.fn, part.fs, S(0)};
            if constexpr (has_rolling)
                f.m = Rolling::apply(p.rolling, k, S(p.particle.kn), part.fn, h[rolling_offset][c]);
            return f;
        }
    }
    template <class S>
    static void add(contact_force<S>& f, const contact_force<S>& bond) noexcept {
        f.fn += bond.fn;
        f.fs += bond.fs;
        f.m += bond.m;
    }
};

/// The laws the scenes of mhbs use. Name new combinations here, never a Cartesian product.
using frictional_law = contact_law<linear_coulomb>;
using rolling_law = contact_law<linear_coulomb, rolling_resistance>;

}  // namespace mhbs::contact
