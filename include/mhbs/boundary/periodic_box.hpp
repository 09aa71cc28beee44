// A doubly periodic box: discs leaving one side re-enter on the other, and pairs interact
// through the minimum image.
#pragma once

#include <cmath>
#include <vector>

#include "mhbs/boundary/domain.hpp"
#include "mhbs/core/error.hpp"
#include "mhbs/core/particle_store.hpp"

namespace mhbs::boundary {

class periodic_box {
public:
    static constexpr bool periodic_x = true, periodic_y = true;

    periodic_box(double x0, double y0, double length_x, double length_y)
        : x0_(x0), y0_(y0), lx_(length_x), ly_(length_y) {}

    void validate() const {
        mhbs::detail::require_finite("periodic_box.x0", x0_);
        mhbs::detail::require_finite("periodic_box.y0", y0_);
        require_positive("periodic_box.length_x", lx_);
        require_positive("periodic_box.length_y", ly_);
    }

    [[nodiscard]] double length_x() const noexcept { return lx_; }
    [[nodiscard]] double length_y() const noexcept { return ly_; }

    template <class S>
    void minimum_image(S& dx, S& dy) const noexcept {
        dx -= S(lx_) * std::nearbyint(dx / S(lx_));
        dy -= S(ly_) * std::nearbyint(dy / S(ly_));
    }

    template <class S>
    domain search_domain(const particle_store<S>&) const noexcept {
        return {x0_, y0_, x0_ + lx_, y0_ + ly_};
    }

    template <class S>
    void rebuild(const particle_store<S>&, double) noexcept {}
    template <class S>
    void apply(particle_store<S>&) noexcept {}
    template <class S>
    void add_stiffness(const particle_store<S>&, std::vector<double>&, std::vector<double>&,
                       std::vector<double>&) const noexcept {}

    /// Wraps centres back into the box.
    template <class S>
    void advance(particle_store<S>& p, double) noexcept {
        for (std::size_t k = 0; k < p.size(); ++k) {
            p.x[k] -= S(lx_) * std::floor((p.x[k] - S(x0_)) / S(lx_));
            p.y[k] -= S(ly_) * std::floor((p.y[k] - S(y0_)) / S(ly_));
        }
    }

    [[nodiscard]] double displacement_since_rebuild() const noexcept { return 0; }

private:
    double x0_, y0_, lx_, ly_;
};

}  // namespace mhbs::boundary
