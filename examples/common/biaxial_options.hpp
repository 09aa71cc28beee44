// The biaxial options that examples/biaxial and benchmarks/tradeoff/knobs share, read with the same
// names, defaults and checks, so a knob run and a biaxial run of the same options are the same test.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <thread>

#include <fmt/format.h>

#include "arguments.hpp"
#include "mhbs/core/error.hpp"
#include "mhbs/protocol/biaxial_settings.hpp"

namespace mhbs_examples {

/// Defaults that biaxial's --preset changes.
struct biaxial_defaults {
    long long particles = 1500;
    double strain_rate = 0.0625, dt_safety = 0.8, density_scaling = 1.0;
    double max_strain = 0.15;
    double sample_strain = 1.0e-4;  // at most a tenth of max_strain unless given explicitly
};

/// Specimen size and seed, (T, sigma_w, sigma_3), shear rate and extent, history interval, time
/// step safety and density scaling, threads; bonds at l_cr = 0.6 mm, l_min = 0.1 l_cr.
inline mhbs::protocol::biaxial_settings common_biaxial_settings(const arguments& a, const biaxial_defaults& d = {}) {
    mhbs::protocol::biaxial_settings s;
    const auto particles = a.integer("particles", d.particles);
    if (particles < 50 || particles > 1000000)
        throw mhbs::invalid_parameter("--particles", double(particles), "[50, 1000000]");
    s.specimen = mhbs::specimen::generation_settings::for_particles(std::size_t(particles), a.number("void-ratio", 0.27));
    s.specimen.seed = std::uint64_t(a.integer("seed", 1));
    s.temperature = a.number("temperature", 274.0);
    s.water_pressure = a.number("water-pressure", 10.0e6);
    s.confining = a.number("confining", 1.0e6);
    s.strain_rate = a.number("strain-rate", d.strain_rate);
    s.max_strain = a.number("max-strain", d.max_strain);
    // Defaults adapt to an explicit --max-strain (a short test keeps at least ten rows and a start
    // ramp inside it); only explicit values that conflict are refused, by validate().
    s.sample_strain = a.number("sample-strain", std::min(d.sample_strain, 0.1 * s.max_strain));
    if (s.max_strain < 2 * s.ramp_strain) s.ramp_strain = 0.5 * s.max_strain;
    s.l_cr = 6.0e-4;
    s.l_min = 0.1 * s.l_cr;
    s.time_step.safety = a.number("dt-safety", d.dt_safety);
    s.time_step.density_scaling = a.number("density-scaling", d.density_scaling);
    s.threads = int(a.integer("threads", 0));
    // More threads than the machine has only makes OpenMP teams spin against each other.
    const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
    const std::string why = fmt::format(" (the hardware threads of this machine; 0 or absent: all {})", cores);
    if (s.threads != 0) mhbs::require_in_closed("--threads", double(s.threads), 1.0, double(cores), why.c_str());
    s.specimen.threads = s.threads;
    return s;
}

}  // namespace mhbs_examples
