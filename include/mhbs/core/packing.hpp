// A packing: disc centres and radii plus the rectangle they were made in. The exchange format
// between generators, files, other codes and simulations.
#pragma once

#include <cstddef>
#include <vector>

namespace mhbs {

struct packing {
    std::vector<double> x, y, r;
    double box_x0 = 0, box_y0 = 0, box_x1 = 0, box_y1 = 0;

    [[nodiscard]] std::size_t size() const noexcept { return r.size(); }
    template <class Ar>
    void serialize(Ar& ar) {
        ar(x)(y)(r)(box_x0)(box_y0)(box_x1)(box_y1);
    }
    void add(double px, double py, double radius) {
        x.push_back(px);
        y.push_back(py);
        r.push_back(radius);
    }
};

}  // namespace mhbs
