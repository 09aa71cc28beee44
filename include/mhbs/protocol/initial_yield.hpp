// State A of the shear stage, initial yield: the first history row where the secant modulus q / eps_a
// falls below a fraction (70 %) of its largest value over the early interval, i.e. where the
// stress-strain curve leaves its initial line. The same rule for bonded and unbonded specimens (a
// count of broken bonds, the first rule, made "breakage at A" a definition instead of a result).
#pragma once

#include <algorithm>

namespace mhbs::protocol {

class initial_yield {
public:
    /// early_strain: the interval that sets the initial modulus (the biaxial protocol uses
    /// max(5 history rows, the platen's start ramp)).
    explicit initial_yield(double early_strain = 0, double fraction = 0.7) noexcept
        : early_(early_strain), fraction_(fraction) {}

    /// Feeds one history row; true exactly once, at the row of initial yield.
    bool add(double eps_a, double q) noexcept {
        const double secant = eps_a > 0 ? q / eps_a : 0.0;
        if (eps_a <= early_) initial_modulus_ = std::max(initial_modulus_, secant);
        const bool below = eps_a > early_ && initial_modulus_ > 0 && secant < fraction_ * initial_modulus_;
        if (found_ || !below) return false;
        found_ = true;
        return true;
    }

    [[nodiscard]] bool found() const noexcept { return found_; }

    template <class Ar>
    void serialize(Ar& ar) {
        ar(early_)(fraction_)(initial_modulus_)(found_);
    }
    [[nodiscard]] double initial_modulus() const noexcept { return initial_modulus_; }

private:
    double early_, fraction_;
    double initial_modulus_ = 0;
    bool found_ = false;
};

}  // namespace mhbs::protocol
