// Inputs of the biaxial test protocol (spec section 8), validated before any work.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>

#include "mhbs/contact/bond_policies.hpp"
#include "mhbs/contact/linear_coulomb.hpp"
#include "mhbs/core/error.hpp"
#include "mhbs/core/time_step.hpp"
#include "mhbs/hydrate/envelope.hpp"
#include "mhbs/hydrate/phase_distance.hpp"
#include "mhbs/protocol/loading.hpp"
#include "mhbs/specimen/layered_compaction.hpp"

namespace mhbs::protocol {

/// Which compile-time phase policy computes the hydrate properties (spec section 5).
enum class phase_choice { paper, signed_ };

inline const char* to_string(phase_choice p) noexcept { return p == phase_choice::paper ? "paper" : "signed"; }

/// Which side boundary the test runs with (a compile-time policy: biaxial_test or rigid_biaxial_test).
enum class side_choice { membrane, rigid_walls };

inline const char* to_string(side_choice s) noexcept { return s == side_choice::membrane ? "membrane" : "rigid_walls"; }

/// When the hydrate bonds form (spec section 3, "order of bonding").
enum class bond_order { consolidate_then_bond, bond_then_consolidate };

inline const char* to_string(bond_order o) noexcept {
    return o == bond_order::consolidate_then_bond ? "consolidate_then_bond" : "bond_then_consolidate";
}

struct biaxial_settings {
    specimen::generation_settings specimen = specimen::generation_settings::for_particles(1500);
    std::string packing_file;  // when set, the specimen is read from this file instead of generated

    double confining = 1.0e6;       // effective confining pressure sigma_3 (Pa)
    double temperature = 274.0;     // T (K)
    double water_pressure = 10.0e6; // sigma_w (Pa)
    double rho_star = 0.9;          // rho_MH / rho_water
    phase_choice phase = phase_choice::paper;
    bool bonds = true;
    side_choice sides = side_choice::membrane;  // recorded in summary.json; picks the test type

    double strain_rate = 0.0625;   // axial strain rate during shear (1/s); the source used 8.33e-4.
                                   // Halving it moves the 1,500-disc peak by 5 % (docs/calibration.md)
    double max_strain = 0.15;      // end of shear (axial strain)
    double sample_strain = 1.0e-4; // one history row per this much axial strain (resolves a peak at 0.02 %)
    double ramp_strain = 5.0e-4;   // the platen reaches full speed after this much axial strain
    loading_choice loading = loading_choice::constant_rate;  // the shear driver (loading.hpp)
    equilibrium_settings equilibrium{};                      // its knobs when loading = equilibrium

    time_step_settings time_step{};
    contact::linear_coulomb::parameters particle{};  // kn_p, ks_p, mu_p (Table 3)
    double rolling_beta = 0.5;                       // beta_p (Table 3)
    double l_cr = 6.0e-4, beta_b = 1.0, l_min = -1.0, mu_b = 0.5;  // bond (Table 3); l_min < 0: 0.1 l_cr
    // The open choices of the bond law (spec sections 3, 4), defaults from docs/calibration.md.
    contact::post_failure post_failure = contact::post_failure::stiff_debris;
    contact::bond_thickness thickness = contact::bond_thickness::bridge;
    bond_order order = bond_order::consolidate_then_bond;
    double membrane_spring = 6.0e6;                  // tension-only link stiffness (N/m)

    double consolidation_tolerance = 0.005;   // mean platen stress within 0.5 % of sigma_3
    double unbalanced_tolerance = 1.0e-4;     // unbalanced force ratio at the end of consolidation
    double consolidation_rate = 0.0;          // largest platen strain rate while consolidating; 0: 2 x strain_rate
    std::int64_t consolidation_max_steps = 500000;
    double platen_damping = 0.7;              // local damping of the consolidating platen's servo

    int threads = 0;

    /// Every field, for checkpoints (the options a resumed run continues with).
    template <class Ar>
    void serialize(Ar& ar) {
        ar(specimen)(packing_file)(confining)(temperature)(water_pressure)(rho_star)(phase)(bonds)(sides);
        ar(strain_rate)(max_strain)(sample_strain)(ramp_strain)(time_step)(particle)(rolling_beta)(l_cr)(beta_b);
        ar(l_min)(mu_b)(post_failure)(thickness)(order)(membrane_spring)(consolidation_tolerance);
        ar(unbalanced_tolerance)(consolidation_rate)(consolidation_max_steps)(platen_damping)(threads);
        ar(loading)(equilibrium);
    }

    void validate() const {
        if (packing_file.empty()) specimen.validate();
        require_in_open_closed("confining", confining, 0.0, 100.0e6, " Pa");
        check_temperature(temperature);
        check_water_pressure(water_pressure);
        require_in_open_closed("rho_star", rho_star, 0.0, 1.2);
        require_in_open_closed("strain_rate", strain_rate, 0.0, 100.0, " 1/s");
        require_in_open_closed("max_strain", max_strain, 0.0, 0.5);
        require_in_open_closed("sample_strain", sample_strain, 0.0, max_strain);
        // The equilibrium driver has no start ramp: each of its moves starts and ends at rest.
        if (loading == loading_choice::constant_rate) require_in_half_open("ramp_strain", ramp_strain, 0.0, max_strain);
        if (loading == loading_choice::equilibrium) {
            equilibrium.validate();
            require_in_open_closed("equilibrium.increment", equilibrium.increment, 0.0, sample_strain,
                                   " (at most sample_strain: a history row is taken at the end of an increment)");
            if (equilibrium.max_increment != 0)
                require_in_closed("equilibrium.max_increment", equilibrium.max_increment, equilibrium.increment,
                                  std::min(0.01, 0.1 * max_strain), " (at most a tenth of max_strain)");
        }
        time_step.validate();
        particle.validate();
        require_in_open("rolling_beta", rolling_beta, 0.0, 2.0);
        check_lcr(l_cr);
        require_in_open("beta_b", beta_b, 0.0, 2.0);
        require_non_negative("mu_b", mu_b);
        require_non_negative("membrane_spring", membrane_spring);
        require_in_open("consolidation_tolerance", consolidation_tolerance, 0.0, 1.0);
        require_in_half_open("platen_damping", platen_damping, 0.0, 1.0);
        require_in_open("unbalanced_tolerance", unbalanced_tolerance, 0.0, 1.0);
        require_in_closed("consolidation_rate", consolidation_rate, 0.0, 100.0, " 1/s");
        require_positive("consolidation_max_steps", double(consolidation_max_steps));
        require_in_closed("threads", threads, 0, 1024);
    }
};

}  // namespace mhbs::protocol
