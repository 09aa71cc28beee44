// What a biaxial test reports while it runs and when it ends: the history rows, the named states,
// the result, and the observer through which the runner hands them out (files, pictures and
// terminal progress stay out of the physics).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "mhbs/hydrate/properties.hpp"
#include "mhbs/protocol/loading.hpp"
#include "mhbs/protocol/specimen_snapshot.hpp"

namespace mhbs::protocol {

/// One history row (spec section 8 outputs). Stresses in Pa, compression positive.
struct biaxial_sample {
    std::int64_t step = 0;
    double time = 0, eps_a = 0, sigma_1 = 0, sigma_3 = 0, q = 0, eps_v = 0;
    std::int64_t bonds_intact = 0;
    std::array<std::int64_t, 4> broken{};  // tension, compression, shear-tension, shear-compression
    double breakage_rate = 0;              // dN_broken / d eps_a over the last interval
    double unbalanced_ratio = 0, kinetic_energy = 0, dt = 0, wall_seconds = 0;
};

/// Named states of the shear stage: O start, A initial yield (secant modulus below 70 % of the
/// initial one), B peak, C/D/E at 2/6/10 % strain.
struct state_marker {
    char name;
    double eps_a;
    double q;
};

struct biaxial_result {
    std::vector<biaxial_sample> history;
    std::vector<state_marker> states;
    double peak_q = 0, eps_a_at_peak = 0, residual_q = 0;
    // Set at the end of the run (residual_strength.hpp), so not in checkpoints.
    double residual_q_std = 0, residual_from = 0;
    std::int64_t bonds_initial = 0;
    double saturation = 0;  // S_MH, Eq. 7 (0 when unbonded)
    double void_ratio = 0;  // of the consolidated specimen, from the membrane polygon
    std::vector<double> layer_void_ratios;
    double generation_void_ratio = 0;
    std::size_t particles = 0;
    double dt = 0, dt_crit = 0;
    std::int64_t steps = 0, consolidation_steps = 0, generation_steps = 0;
    double wall_seconds = 0;
    double inertial_number = 0;         // eps_dot d50 sqrt(rho_s / p)
    double inertial_number_source = 0;  // eps_dot sqrt(m / p), the source's Eq. 13
    double consolidation_error = 0;     // |mean platen stress - sigma_3| / sigma_3 at the end
    double consolidation_error_top = 0, consolidation_error_bottom = 0;
    double consolidation_unbalanced = 0;
    mh_properties hydrate{};
    double bond_stiffness_min = 0, bond_stiffness_max = 0;
    bool peak_in_ramp = false;  // the peak came while the platen was still speeding up
    std::vector<increment_record> increments;  // the equilibrium driver's increments (none at constant rate)

    /// Increments whose hold hit the step cap.
    [[nodiscard]] std::int64_t capped_increments() const noexcept {
        std::int64_t n = 0;
        for (const auto& r : increments) n += r.capped;
        return n;
    }
    /// Shear steps spent holding the platen still.
    [[nodiscard]] std::int64_t relax_steps() const noexcept {
        std::int64_t n = 0;
        for (const auto& r : increments) n += r.relax_steps;
        return n;
    }

    /// Everything but `hydrate` (recomputed from the settings), for checkpoints.
    template <class Ar>
    void serialize(Ar& ar) {
        ar(history)(states)(peak_q)(eps_a_at_peak)(residual_q)(bonds_initial)(saturation)(void_ratio);
        ar(layer_void_ratios)(generation_void_ratio)(particles)(dt)(dt_crit)(steps)(consolidation_steps);
        ar(generation_steps)(wall_seconds)(inertial_number)(inertial_number_source)(consolidation_error);
        ar(consolidation_error_top)(consolidation_error_bottom)(consolidation_unbalanced)(bond_stiffness_min);
        ar(bond_stiffness_max)(peak_in_ramp)(increments);
    }
};

/// What the runner tells an observer. Every member is optional.
struct biaxial_observer {
    std::function<void(const std::string& stage, const std::string& message)> log;
    std::function<void(const biaxial_sample&, const biaxial_result&)> sample;
    std::function<void(const specimen_snapshot&, const biaxial_result&)> snapshot;
    std::function<void(const std::string& stage, double fraction, const biaxial_sample&, double steps_per_second,
                       double seconds_left)>
        progress;
    /// Frames: every `frame_strain` of axial strain (0: none) the shear stage hands `frame` a
    /// snapshot (state 'F'). Checked once per history row, so frames off cost nothing per step.
    double frame_strain = 0;
    std::function<void(const specimen_snapshot&, const biaxial_result&)> frame;
    /// The equilibrium driver's increments, each when it ends (res.increments.back()).
    std::function<void(const increment_record&, const biaxial_result&)> increment;
    /// Checkpoints: the observer's own state as bytes, stored with the run's, and its restoring.
    std::function<std::string()> save;
    std::function<void(std::string_view, const biaxial_result&)> restore;
};

}  // namespace mhbs::protocol
