// One simulation type composed at compile time from a scene configuration.
//
// A configuration names the scalar type, the contact law, the integrator, the neighbour search
// and the boundary. The composition is checked slot by slot with readable static_asserts, and the
// whole step is then ordinary inlined code: no virtual call, no heap object per contact.
//
// One step (leapfrog, velocities at half steps):
//   1. rebuild the contact list when the search margin may have been used up (and re-check dt);
//   2. contact forces per contact into contact columns (parallel, no shared writes);
//   3. gather per particle through the CSR incidence index (parallel, fixed order);
//   4. boundary forces (walls, membranes) in a fixed serial order;
//   5. integrate (which also reports the fastest disc and a NaN probe), move the boundary, watch
//      for NaN or a blow-up.
// Steps 2 to 5 run in one parallel region. Steps 2, 3 and 5 write each output from exactly one
// loop iteration, so the result is the same bits for any number of threads.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "mhbs/boundary/concepts.hpp"
#include "mhbs/contact/concepts.hpp"
#include "mhbs/contact/kinematics.hpp"
#include "mhbs/core/contact_store.hpp"
#include "mhbs/core/error.hpp"
#include "mhbs/core/packing.hpp"
#include "mhbs/core/particle_store.hpp"
#include "mhbs/core/time_step.hpp"
#include "mhbs/integrate/concepts.hpp"
#include "mhbs/neighbour/concepts.hpp"

#include "mhbs/core/parallel.hpp"

namespace mhbs {

template <class Config>
class simulation {
public:
    using scalar = typename Config::scalar;
    using contact_law = typename Config::contact_law;
    using integrator = typename Config::integrator;
    using neighbour_search = typename Config::neighbour;
    using boundary_type = typename Config::boundary;
    using contacts_type = contact_store<scalar, contact_law::history_size>;

    static_assert(std::is_floating_point_v<scalar>, "mhbs: Config::scalar must be float or double");
    static_assert(contact::ContactLaw<contact_law>,
                  "mhbs: Config::contact_law does not satisfy mhbs::contact::ContactLaw (compose it with "
                  "mhbs::contact::contact_law<Particle, Rolling, Bond>)");
    static_assert(integrate::Integrator<integrator>,
                  "mhbs: Config::integrator does not satisfy mhbs::integrate::Integrator");
    static_assert(neighbour::NeighbourSearch<neighbour_search>,
                  "mhbs: Config::neighbour does not satisfy mhbs::neighbour::NeighbourSearch");
    static_assert(boundary::Boundary<boundary_type>, "mhbs: Config::boundary does not satisfy mhbs::boundary::Boundary");

    struct settings {
        typename contact_law::parameters contact{};
        typename integrator::parameters integration{};
        typename neighbour_search::parameters neighbours{};
        time_step_settings time_step{};
        double density = 2600.0;  // solid density rho_s (kg/m^3), Table 3
        int threads = 0;          // OpenMP threads of this simulation's work; 0 keeps the runtime's default
        std::size_t parallel_min_items = parallel_threshold;  // a step with fewer rows and discs runs on one thread

        void validate() const {
            contact.validate();
            integration.validate();
            neighbours.validate();
            time_step.validate();
            require_positive("density", density);
            require_in_closed("threads", threads, 0, 1024);
        }
    };

    /// Checks everything before any work: parameters, discs, boundary.
    simulation(const settings& s, boundary_type b, const packing& discs) : settings_(s), boundary_(std::move(b)) {
        settings_.validate();
        boundary_.validate();
        validate_discs(discs);
        const thread_scope threads(settings_.threads);
        particles_.reserve(discs.size());
        for (std::size_t k = 0; k < discs.size(); ++k)
            particles_.add(discs.x[k], discs.y[k], discs.r[k], settings_.density);
        if (settings_.time_step.density_scaling != 1.0) particles_.scale_mass_and_inertia(settings_.time_step.density_scaling);
        r_min_ = discs.size() ? *std::min_element(discs.r.begin(), discs.r.end()) : 1.0;
        check_overlaps();
        dt_ = settings_.time_step.mode == time_step_mode::automatic ? 0.0 : settings_.time_step.dt;
        rebuild();
        if (settings_.time_step.mode == time_step_mode::fixed && dt_ > critical_.dt)
            throw invalid_parameter("time_step.dt", dt_,
                                    fmt::format("(0, {:.6g}] s: {}", critical_.dt, critical_.describe()));
    }

    // --- running ---------------------------------------------------------------------------

    void step() {
        const thread_scope threads(settings_.threads);
        if (needs_rebuild()) rebuild();
        const auto report = forces_and_motion();
        boundary_.advance(particles_, dt_);
        watch(report);
        // Upper bound of any disc's travel since the rebuild, for the Verlet trigger: no extra pass.
        travel_bound_ += std::sqrt(double(report.fastest2)) * dt_;
        time_ += dt_;
        ++steps_;
    }

    void run(std::int64_t n) {
        const thread_scope threads(settings_.threads);
        for (std::int64_t k = 0; k < n; ++k) step();
    }

    /// Forces a rebuild at the next step (after moving discs or changing the boundary by hand).
    void invalidate_contacts() noexcept { force_rebuild_ = true; }

    // --- state -----------------------------------------------------------------------------

    [[nodiscard]] const particle_store<scalar>& particles() const noexcept { return particles_; }
    [[nodiscard]] particle_store<scalar>& particles() noexcept { return particles_; }
    [[nodiscard]] const contacts_type& contacts() const noexcept { return contacts_; }
    [[nodiscard]] contacts_type& contacts() noexcept { return contacts_; }
    [[nodiscard]] const boundary_type& boundary() const noexcept { return boundary_; }
    [[nodiscard]] boundary_type& boundary() noexcept { return boundary_; }
    [[nodiscard]] const settings& parameters() const noexcept { return settings_; }
    [[nodiscard]] typename contact_law::parameters& contact_parameters() noexcept { return settings_.contact; }

    [[nodiscard]] double time() const noexcept { return time_; }
    [[nodiscard]] std::int64_t step_count() const noexcept { return steps_; }
    [[nodiscard]] double dt() const noexcept { return dt_; }
    [[nodiscard]] const critical_step& critical() const noexcept { return critical_; }
    [[nodiscard]] std::int64_t rebuild_count() const noexcept { return rebuilds_; }
    [[nodiscard]] double kinetic_energy() const noexcept { return particles_.kinetic_energy(); }

    /// Mean unbalanced force over mean contact force (PFC's convergence measure); 0 when no contact
    /// carries force. Uses the forces of the last step.
    [[nodiscard]] double unbalanced_force_ratio() const noexcept {
        double unbalanced = 0, carried = 0;
        std::size_t loaded = 0;
        const auto& g = settings_.integration;
        for (std::size_t p = 0; p < particles_.size(); ++p) {
            const double m = particles_.mass(p);
            unbalanced += std::hypot(double(particles_.fx[p]) + m * g.gravity_x, double(particles_.fy[p]) + m * g.gravity_y);
        }
        for (std::size_t c = 0; c < contacts_.size(); ++c) {
            const double f = std::hypot(double(contacts_.fx[c]), double(contacts_.fy[c]));
            if (f > 0) {
                carried += f;
                ++loaded;
            }
        }
        if (loaded == 0 || particles_.size() == 0) return 0.0;
        return (unbalanced / double(particles_.size())) / (carried / double(loaded));
    }

    // --- bonds (only in scenes whose law has a bond part) -----------------------------------

    /// Forms bonds on every pair the law's bond part accepts within its reach (for the hydrate
    /// bond: a gap below l_cr, touching pairs included, spec section 3). Call once, after
    /// consolidation; returns the number formed.
    std::size_t form_bonds()
        requires(contact_law::has_bond)
    {
        // Bonds form once per run (spec section 3); a second call would re-bond pairs whose bond
        // already failed and was deleted.
        if (bonds_formed_)
            throw simulation_error(steps_, "form_bonds() was already called; bonds never form later in a run");
        bonds_formed_ = true;
        const thread_scope threads(settings_.threads);
        rebuild(contact_law::reach(settings_.contact));
        auto h = contacts_.history_columns();
        std::size_t formed = 0;
        for (std::size_t k = 0; k < contacts_.size(); ++k)
            formed += contact_law::form(settings_.contact, kinematics(contacts_.i[k], contacts_.j[k]), h.data(), k);
        bonds_.formed += formed;
        update_time_step();
        check_fixed_step();
        return formed;
    }

    /// The bond part's failure log.
    [[nodiscard]] const typename contact_law::failure_log& bonds() const noexcept
        requires(contact_law::has_bond)
    {
        return bonds_;
    }

    /// Sets the progress variable stored with each bond failure (e.g. the axial strain).
    void set_bond_tag(double tag) noexcept
        requires(contact_law::has_bond)
    {
        bonds_.tag = tag;
    }

    [[nodiscard]] std::size_t intact_bonds() const noexcept
        requires(contact_law::has_bond)
    {
        return contact_law::count_intact(contacts_.history_columns().data(), contacts_.size());
    }

    /// Contact row k's bond as typed values (state, failure mode, stiffness, width).
    [[nodiscard]] auto bond_at(std::size_t k) const noexcept
        requires(contact_law::has_bond)
    {
        return contact_law::bond_at(contacts_.history_columns().data(), k);
    }

    /// The whole dynamic state (discs, contacts with their history, boundary, time, step count,
    /// time-step bound, bond log), for checkpoints (core/archive.hpp). The settings are not in it:
    /// a simulation built with the same settings reads it back and continues bit for bit.
    template <class Ar>
    void serialize(Ar& ar) {
        ar(particles_)(contacts_)(boundary_)(travel_bound_)(critical_)(dt_)(time_)(r_min_)(steps_)(rebuilds_);
        ar(force_rebuild_)(bonds_formed_);
        if constexpr (contact_law::has_bond) ar(bonds_);
        if constexpr (Ar::reading) {
            if (!contacts_.fits(particles_.size())) ar.fail("its contacts do not fit its discs");
            if (!(dt_ > 0) || !std::isfinite(dt_)) ar.fail(fmt::format("its time step {} is not positive", dt_));
        }
    }

    /// Rebuilds contacts now with a wider margin (e.g. to find pairs across a gap for bonding).
    void rebuild(double extra_margin = 0.0) {
        const thread_scope threads(settings_.threads);
        const double margin = settings_.neighbours.skin + extra_margin;
        neighbour_search::candidates(particles_, boundary_, margin, candidates_);
        contacts_.rebuild(candidates_, particles_.size(), [this](std::size_t c) {
            return contact_law::keeps_alive(std::as_const(contacts_).history_columns().data(), c);
        });
        boundary_.rebuild(particles_, margin);
        travel_bound_ = 0.0;
        force_rebuild_ = false;
        ++rebuilds_;
        update_time_step();
    }

private:
    settings settings_;
    boundary_type boundary_;
    particle_store<scalar> particles_;
    contacts_type contacts_;
    std::vector<particle_pair> candidates_;
    double travel_bound_ = 0;  // sum over steps of the largest speed times dt since the rebuild
    stiffness_sums stiffness_;
    critical_step critical_;
    double dt_ = 0, time_ = 0, r_min_ = 1;
    std::int64_t steps_ = 0, rebuilds_ = 0;
    bool force_rebuild_ = false;
    bool bonds_formed_ = false;
    [[no_unique_address]] typename contact_law::failure_log bonds_;
    // Bond failures per force block in the current step (scratch, not state); nothing without bonds.
    struct no_block_counts {};
    [[no_unique_address]] std::conditional_t<contact_law::has_bond, std::vector<std::size_t>, no_block_counts>
        failed_in_block_;

    static void validate_discs(const packing& d) {
        if (d.x.size() != d.r.size() || d.y.size() != d.r.size())
            throw invalid_parameter("packing", "x, y and r must have the same length");
        for (std::size_t k = 0; k < d.size(); ++k) {
            mhbs::detail::require_finite(fmt::format("disc[{}].x", k), d.x[k]);
            mhbs::detail::require_finite(fmt::format("disc[{}].y", k), d.y[k]);
            require_positive(fmt::format("disc[{}].r", k), d.r[k]);
        }
    }

    void check_overlaps() {
        neighbour_search::candidates(particles_, boundary_, 0.0, candidates_);
        for (const auto& pr : candidates_) {
            scalar dx = particles_.x[pr.j] - particles_.x[pr.i], dy = particles_.y[pr.j] - particles_.y[pr.i];
            boundary_.minimum_image(dx, dy);
            const double ri = particles_.r[pr.i], rj = particles_.r[pr.j];
            const double overlap = ri + rj - std::hypot(double(dx), double(dy));
            if (overlap > std::min(ri, rj))
                throw invalid_parameter(fmt::format("overlap of discs {} and {}", pr.i, pr.j), overlap,
                                        fmt::format("<= the smaller radius, {} m", std::min(ri, rj)));
        }
    }

    [[nodiscard]] bool needs_rebuild() const noexcept {
        const double skin = settings_.neighbours.skin;
        if (force_rebuild_ || skin <= 0.0) return true;
        return 2.0 * travel_bound_ + boundary_.displacement_since_rebuild() >= skin;
    }

    contact::contact_kinematics<scalar> kinematics(std::size_t i, std::size_t j) const noexcept {
        const auto& p = particles_;
        scalar dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
        boundary_.minimum_image(dx, dy);
        return contact::compute_kinematics<scalar>(dx, dy, p.r[i], p.r[j], p.vx[j] - p.vx[i], p.vy[j] - p.vy[i],
                                                   p.w[i], p.w[j], scalar(dt_));
    }

    /// First item of block b when n items are split into `blocks` fixed blocks (b = blocks: n).
    [[nodiscard]] static std::size_t block_edge(std::size_t n, int b, int blocks) noexcept {
        return n * std::size_t(b) / std::size_t(blocks);
    }

    /// Contact forces, bond log, gather, boundary forces and integration of one step, in one
    /// parallel region: one team wake-up and join per step instead of three. Each part splits its
    /// items into fixed blocks and writes each output from one block, so the result does not
    /// depend on the team size.
    integrate::step_report<scalar> forces_and_motion() {
        const std::size_t rows = contacts_.size(), n = particles_.size();
        const bool parallel = std::max(rows, n) >= settings_.parallel_min_items;
        const int blocks = parallel ? max_threads() : 1;
        if constexpr (contact_law::has_bond) failed_in_block_.assign(std::size_t(blocks), 0);
        scalar fastest2 = 0, probe = 0;
MHBS_OMP(omp parallel if (blocks > 1))
        {
            // Fixed blocks, each one plain vectorisable loop (an OpenMP-outlined loop reads its
            // shared pointers through a struct and does not vectorise).
MHBS_OMP(omp for schedule(static, 1))
            for (int b = 0; b < blocks; ++b) {
                const std::size_t begin = block_edge(rows, b, blocks), end = block_edge(rows, b + 1, blocks);
                force_block(begin, end);
                // Counted here, in parallel and while the block's rows are in cache: the serial log
                // scan over every row was 4-5 % of a 1-thread bonded step (24,000 discs, perf).
                if constexpr (contact_law::has_bond)
                    failed_in_block_[std::size_t(b)] = contact_law::count_failed(
                        std::as_const(contacts_).history_columns().data(), begin, end);
            }
            // The log touches only the step-event column, which the gather does not read.
            if constexpr (contact_law::has_bond) {
MHBS_OMP(omp single nowait)
                log_failures();
            }
MHBS_OMP(omp for schedule(static, 1))
            for (int b = 0; b < blocks; ++b) gather_block(block_edge(n, b, blocks), block_edge(n, b + 1, blocks));
MHBS_OMP(omp single)
            boundary_.apply(particles_);
MHBS_OMP(omp for schedule(static, 1) reduction(max : fastest2) reduction(+ : probe))
            for (int b = 0; b < blocks; ++b) {
                const auto r = integrator::step(settings_.integration, particles_, scalar(dt_),
                                                block_edge(n, b, blocks), block_edge(n, b + 1, blocks));
                fastest2 = std::max(fastest2, r.fastest2);
                probe += r.probe;
            }
        }
        return {fastest2, probe};
    }

    /// Failures into the bond log, serially in row order (deterministic), over the blocks that had any.
    void log_failures() {
        const std::size_t n = contacts_.size();
        const int blocks = int(failed_in_block_.size());
        for (int b = 0; b < blocks; ++b)
            if (failed_in_block_[std::size_t(b)] > 0)
                contact_law::log_failures(bonds_, contacts_.history_columns().data(), contacts_.i.data(),
                                          contacts_.j.data(), block_edge(n, b, blocks), block_edge(n, b + 1, blocks),
                                          steps_, time_);
    }

    void force_block(std::size_t begin, std::size_t end) {
        auto h = contacts_.history_columns();
        auto& c = contacts_;
        const auto& law = settings_.contact;
        const auto& p = particles_;
        // Raw restrict pointers: through the vectors' members the compiler must assume every store
        // may change the next iteration's inputs, and it gives up on vectorising the loop.
        const std::uint32_t* __restrict ci = c.i.data();
        const std::uint32_t* __restrict cj = c.j.data();
        const scalar* __restrict x = p.x.data();
        const scalar* __restrict y = p.y.data();
        const scalar* __restrict vx = p.vx.data();
        const scalar* __restrict vy = p.vy.data();
        const scalar* __restrict w = p.w.data();
        const scalar* __restrict r = p.r.data();
        scalar* __restrict fn = c.fn.data();
        scalar* __restrict fs = c.fs.data();
        scalar* __restrict m = c.m.data();
        scalar* __restrict fx = c.fx.data();
        scalar* __restrict fy = c.fy.data();
        scalar* const* __restrict hist = h.data();
        const scalar dt = scalar(dt_);
        const auto& box = boundary_;
MHBS_OMP(omp simd)
        for (std::size_t k = begin; k < end; ++k) {
            const std::uint32_t i = ci[k], j = cj[k];
            scalar dx = x[j] - x[i], dy = y[j] - y[i];
            box.minimum_image(dx, dy);
            const auto kin = contact::compute_kinematics<scalar>(dx, dy, r[i], r[j], vx[j] - vx[i], vy[j] - vy[i],
                                                                 w[i], w[j], dt);
            contact::contact_force<scalar> f;
            if constexpr (contact_law::has_deferred_bond) f = contact_law::evaluate_deferred(law, kin, hist, k);
            else f = contact_law::evaluate(law, kin, hist, k);
            fn[k] = f.fn;
            fs[k] = f.fs;
            if constexpr (contact_law::has_rolling || contact_law::has_bond) m[k] = f.m;  // else stays 0
            // Force on i: -Fn n + Fs t with t = (-ny, nx).
            fx[k] = -f.fn * kin.nx - f.fs * kin.ny;
            fy[k] = -f.fn * kin.ny + f.fs * kin.nx;
        }
        if constexpr (contact_law::has_deferred_bond) {
            // Pass 2: the few bonds near their envelope, scalar (log and pow).
            for (std::size_t k = begin; k < end; ++k) {
                if (!contact_law::pending(hist, k)) continue;
                const std::uint32_t i = ci[k], j = cj[k];
                const auto kin = kinematics(i, j);
                const auto f = contact_law::resolve(law, kin, hist, k);
                fn[k] += f.fn;
                fs[k] += f.fs;
                m[k] += f.m;
                fx[k] = -fn[k] * kin.nx - fs[k] * kin.ny;
                fy[k] = -fn[k] * kin.ny + fs[k] * kin.nx;
            }
        }
    }

    /// Sum of the contact forces and moments on discs [lo, hi), from the CSR incidence lists. Not
    /// inlined (one call per block) so that a profile still tells the gather from the rest.
    [[gnu::noinline]] void gather_block(std::size_t lo, std::size_t hi) {
        auto& p = particles_;
        const auto& c = contacts_;
        for (std::size_t q = lo; q < hi; ++q) {
            scalar fx = 0, fy = 0, t = 0;
            const scalar rq = p.r[q];
            for (std::uint32_t e = c.offsets[q]; e < c.offsets[q + 1]; ++e) {
                // Branch-free: disc j receives the opposite force and moment, the same shear torque.
                const std::uint32_t entry = c.incidence[e];
                const std::uint32_t k = entry >> 1;
                const scalar sign = scalar(1) - scalar(2) * scalar(entry & 1u);
                fx += sign * c.fx[k];
                fy += sign * c.fy[k];
                if constexpr (contact_law::has_rolling || contact_law::has_bond)
                    t += c.fs[k] * rq + sign * c.m[k];
                else
                    t += c.fs[k] * rq;
            }
            p.fx[q] = fx;
            p.fy[q] = fy;
            p.torque[q] = t;
        }
    }

    void watch(const integrate::step_report<scalar>& report) const {
        const auto& p = particles_;
        // A NaN never wins a max, so the probe (a sum of zeros) catches it; only then is the culprit
        // looked for.
        if (!std::isfinite(double(report.fastest2)) || !(report.probe == scalar(0))) {
            for (std::size_t k = 0; k < p.size(); ++k)
                if (!std::isfinite(double(p.x[k]) + double(p.y[k]) + double(p.w[k])))
                    throw simulation_error(steps_, fmt::format("non-finite state of particle {} (x, y or spin is NaN)", k));
            throw simulation_error(steps_, "non-finite velocity: the run became unstable");
        }
        const double travel = std::sqrt(double(report.fastest2)) * dt_;
        if (travel > 0.1 * r_min_)
            throw simulation_error(steps_, fmt::format("blow-up: a disc moved {:.3g} m in one step, more than a tenth "
                                                       "of the smallest radius ({:.3g} m); dt = {:.4g} s, {}",
                                                       travel, r_min_, dt_, critical_.describe()));
    }

    void check_fixed_step() const {
        if (settings_.time_step.mode == time_step_mode::fixed && dt_ > critical_.dt)
            throw simulation_error(steps_, fmt::format("fixed time_step.dt = {:.4g} s is above the stability bound: {}",
                                                       dt_, critical_.describe()));
    }

    void update_time_step() {
        const auto& p = particles_;
        const std::size_t n = p.size();
        stiffness_.reset(n);
        const auto h = contacts_.history_columns();
        const auto& law = settings_.contact;
        for (std::size_t k = 0; k < contacts_.size(); ++k) {
            const std::uint32_t i = contacts_.i[k], j = contacts_.j[k];
            const auto kin = kinematics(i, j);
            const auto s = contact_law::stiffness(law, kin, h.data(), k);
            if (s.kn == 0 && s.ks == 0 && s.km == 0) continue;
            const double nx2 = double(kin.nx) * kin.nx, ny2 = double(kin.ny) * kin.ny;
            for (std::uint32_t q : {i, j}) {
                stiffness_.kx[q] += s.kn * nx2 + s.ks * ny2;
                stiffness_.ky[q] += s.kn * ny2 + s.ks * nx2;
                stiffness_.kr[q] += s.ks * double(p.r[q]) * p.r[q] + s.km;
            }
        }
        boundary_.add_stiffness(p, stiffness_.kx, stiffness_.ky, stiffness_.kr);
        const auto one = contact_law::single_contact_stiffness(law, 1.0);
        critical_ = critical_time_step(
            stiffness_, n, [&](std::size_t q) { return p.mass(q); }, [&](std::size_t q) { return p.inertia(q); },
            std::max(one.kn, one.ks), [&](std::size_t q) {
                const auto s = contact_law::single_contact_stiffness(law, double(p.r[q]));
                return s.ks * double(p.r[q]) * p.r[q] + s.km;
            });
        if constexpr (requires(const boundary_type& b) { b.critical_time_step(); }) {
            const critical_step own = boundary_.critical_time_step();
            if (own.dt < critical_.dt) critical_ = own;
        }
        switch (settings_.time_step.mode) {
            case time_step_mode::automatic: dt_ = settings_.time_step.safety * critical_.dt; break;
            case time_step_mode::fixed:
                if (steps_ > 0) check_fixed_step();
                break;
            case time_step_mode::fixed_unguarded: break;
        }
    }
};

}  // namespace mhbs
