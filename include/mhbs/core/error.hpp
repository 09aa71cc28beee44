// Exception types of mhbs and the input checks that raise them.
//
// Every check names the parameter, the offending value and the valid range, so a researcher can
// fix the input without reading the source. The checks are plain functions (not templates): they
// sit on cold paths and keep message formatting out of the hot kernels.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <fmt/format.h>

namespace mhbs {

/// Base class of everything mhbs throws.
class error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Bad input, detected before any work starts.
class invalid_parameter : public error {
public:
    invalid_parameter(std::string name, double value, std::string valid_range)
        : error(fmt::format("invalid {}: {} (valid range: {})", name, value, valid_range)),
          name_(std::move(name)), value_(value), valid_range_(std::move(valid_range)) {}
    invalid_parameter(std::string name, std::string message)
        : error(fmt::format("invalid {}: {}", name, message)), name_(std::move(name)),
          value_(std::numeric_limits<double>::quiet_NaN()) {}

    [[nodiscard]] const std::string& name() const noexcept { return name_; }
    [[nodiscard]] double value() const noexcept { return value_; }
    [[nodiscard]] const std::string& valid_range() const noexcept { return valid_range_; }

private:
    std::string name_;
    double value_;
    std::string valid_range_;
};

/// A run that went wrong (NaN, blow-up, a fixed time step above the stability bound).
class simulation_error : public error {
public:
    simulation_error(std::int64_t step, const std::string& message)
        : error(fmt::format("step {}: {}", step, message)), step_(step) {}
    [[nodiscard]] std::int64_t step() const noexcept { return step_; }

private:
    std::int64_t step_;
};

namespace detail {

inline void require_finite(const std::string& name, double value) {
    if (!std::isfinite(value)) throw invalid_parameter(name, value, "a finite number");
}

}  // namespace detail

/// value > 0 and finite.
inline void require_positive(const std::string& name, double value) {
    detail::require_finite(name, value);
    if (!(value > 0.0)) throw invalid_parameter(name, value, "> 0");
}

/// value >= 0 and finite.
inline void require_non_negative(const std::string& name, double value) {
    detail::require_finite(name, value);
    if (!(value >= 0.0)) throw invalid_parameter(name, value, ">= 0");
}

/// lo <= value <= hi (closed interval).
inline void require_in_closed(const std::string& name, double value, double lo, double hi,
                              const char* unit = "") {
    detail::require_finite(name, value);
    if (!(value >= lo && value <= hi))
        throw invalid_parameter(name, value, fmt::format("[{}, {}]{}", lo, hi, unit));
}

/// lo <= value < hi (half-open interval).
inline void require_in_half_open(const std::string& name, double value, double lo, double hi,
                                 const char* unit = "") {
    detail::require_finite(name, value);
    if (!(value >= lo && value < hi))
        throw invalid_parameter(name, value, fmt::format("[{}, {}){}", lo, hi, unit));
}

/// lo < value < hi (open interval).
inline void require_in_open(const std::string& name, double value, double lo, double hi,
                            const char* unit = "") {
    detail::require_finite(name, value);
    if (!(value > lo && value < hi))
        throw invalid_parameter(name, value, fmt::format("({}, {}){}", lo, hi, unit));
}

/// lo < value <= hi.
inline void require_in_open_closed(const std::string& name, double value, double lo, double hi,
                                   const char* unit = "") {
    detail::require_finite(name, value);
    if (!(value > lo && value <= hi))
        throw invalid_parameter(name, value, fmt::format("({}, {}]{}", lo, hi, unit));
}

}  // namespace mhbs
