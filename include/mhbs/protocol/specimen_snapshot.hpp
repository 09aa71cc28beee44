// The state of a biaxial specimen at one named state (O A B C D E): plain data that pictures,
// files and analyses read without knowing the simulation type.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mhbs/contact/bond_state.hpp"

namespace mhbs::protocol {

/// Disc state at one named state, enough to draw it or to analyse it later.
struct specimen_snapshot {
    char state = 'O';
    double eps_a = 0;
    std::vector<double> x, y, r, rotation;
    std::vector<std::array<double, 2>> left_chain, right_chain;
    double bottom = 0, top = 0;
    std::vector<std::array<double, 3>> broken_bonds;  // midpoint x, y and failure mode 1-4
    std::int64_t bonds_intact = 0;
    // For the VTK files (io/vtk.hpp): velocities and spins; force-carrying contacts by disc pair with
    // fn (compression > 0) and fs; every bond formed by disc pair, mode 0 while intact, else the
    // failure mode 1-4.
    std::vector<double> vx, vy, w;
    std::vector<std::array<std::uint32_t, 2>> contact_pairs;
    std::vector<std::array<double, 2>> contact_forces;
    std::vector<std::array<std::uint32_t, 2>> bond_pairs;
    std::vector<std::uint8_t> bond_modes;

    template <class Ar>
    void serialize(Ar& ar) {
        ar(state)(eps_a)(x)(y)(r)(rotation)(left_chain)(right_chain)(bottom)(top)(broken_bonds)(bonds_intact);
        ar(vx)(vy)(w)(contact_pairs)(contact_forces)(bond_pairs)(bond_modes);
    }

    /// x_i, y_i, x_j, y_j, fn of the contacts with a normal force (compression > 0), for force chains.
    [[nodiscard]] std::vector<std::array<double, 5>> normal_force_lines() const {
        std::vector<std::array<double, 5>> lines;
        for (std::size_t k = 0; k < contact_pairs.size(); ++k)
            if (contact_forces[k][0] != 0.0) {
                const auto [i, j] = contact_pairs[k];
                lines.push_back({x[i], y[i], x[j], y[j], contact_forces[k][0]});
            }
        return lines;
    }
};

template <class Simulation>
specimen_snapshot take_snapshot(char state, const Simulation& sim, double eps_a) {
    specimen_snapshot s;
    s.state = state;
    s.eps_a = eps_a;
    const auto& p = sim.particles();
    for (std::size_t k = 0; k < p.size(); ++k) {
        s.x.push_back(p.x[k]);
        s.y.push_back(p.y[k]);
        s.r.push_back(p.r[k]);
        s.rotation.push_back(p.rotation[k]);
        s.vx.push_back(p.vx[k]);
        s.vy.push_back(p.vy[k]);
        s.w.push_back(p.w[k]);
    }
    const auto& b = sim.boundary();
    s.left_chain = b.side_outline(0);
    s.right_chain = b.side_outline(1);
    s.bottom = b.bottom();
    s.top = b.top();
    for (const auto& e : sim.bonds().events)
        s.broken_bonds.push_back({0.5 * (p.x[e.i] + p.x[e.j]), 0.5 * (p.y[e.i] + p.y[e.j]), double(int(e.mode))});
    const auto& c = sim.contacts();
    for (std::size_t k = 0; k < c.size(); ++k)
        if (c.fn[k] != 0.0 || c.fs[k] != 0.0) {
            s.contact_pairs.push_back({c.i[k], c.j[k]});
            s.contact_forces.push_back({double(c.fn[k]), double(c.fs[k])});
        }
    for (std::size_t k = 0; k < c.size(); ++k)
        if (sim.bond_at(k).state == contact::bond_state::intact) {  // debris and deleted bonds are in the failure log
            s.bond_pairs.push_back({c.i[k], c.j[k]});
            s.bond_modes.push_back(0);
        }
    for (const auto& e : sim.bonds().events) {
        s.bond_pairs.push_back({e.i, e.j});
        s.bond_modes.push_back(std::uint8_t(e.mode));
    }
    s.bonds_intact = std::int64_t(sim.intact_bonds());
    return s;
}

}  // namespace mhbs::protocol
