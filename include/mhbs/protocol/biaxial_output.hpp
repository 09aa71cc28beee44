// The result folder of a biaxial test, written as the test goes so a crash loses nothing computed:
//   history.csv   one row per sample interval, flushed at once (deterministic: no wall-clock in it)
//   timing.csv    wall-clock seconds per row (separate, since it differs run to run)
//   particles_<S>.csv  disc state at the named states; broken_bonds_<S>.csv (midpoint, mode 1-4)
//                      and contacts_<S>.csv (centres of the pair, normal and shear force) with it
//   summary.json  written (atomically) at the end
//   vtk/particles_<S>.vtp, contacts_<S>.vtp, bonds_<S>.vtp  ParaView files of each named state,
//                      indexed by vtk/states.pvd (timestep = eps_a)
//   with frames on (set_frame_strain): every frame_strain of axial strain, from O on,
//   vtk/particles_<kkkk>.vtp (and contacts_, bonds_) indexed by vtk/particles.pvd (contacts.pvd,
//   bonds.pvd), and frames/particles_<kkkk>.csv (x, y, r, rotation) indexed by frames/frames.csv
//   (frame, eps_a), the data of measure/band_evolution.hpp. Indexes are rewritten whole after each
//   frame (tmp + rename), so a crash leaves complete frames and a complete index.
// Pictures are drawn by a callback so the layer that draws them stays separate from the physics.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/os.h>

#include "mhbs/io/csv_log.hpp"
#include "mhbs/core/archive.hpp"
#include "mhbs/io/json_object.hpp"
#include "mhbs/io/specimen_picture.hpp"  // mosaic_colours
#include "mhbs/io/vtk.hpp"
#include "mhbs/protocol/biaxial_protocol.hpp"

namespace mhbs::protocol {

/// Mosaic block ids from the discs' positions at the start of shear: blocks about 4 d50 wide.
/// One rule for the PNG snapshots and the VTK files, so their colours match.
inline std::vector<std::uint32_t> mosaic_at_start(const specimen_snapshot& o) {
    double x0 = 1e300, x1 = -1e300, rsum = 0;
    for (std::size_t k = 0; k < o.x.size(); ++k) {
        x0 = std::min(x0, o.x[k] - o.r[k]);
        x1 = std::max(x1, o.x[k] + o.r[k]);
        rsum += o.r[k];
    }
    const double block = 8.0 * rsum / double(std::max<std::size_t>(1, o.x.size()));
    const int columns = std::max(2, int(std::lround((x1 - x0) / block)));
    const int rows = std::max(2, int(std::lround((o.top - o.bottom) / block)));
    return io::mosaic_colours(o.x, o.y, x0, o.bottom, x1, o.top, columns, rows);
}


class biaxial_output {
public:
    using picture_writer = std::function<void(const specimen_snapshot&, const std::string& directory)>;
    using chart_writer = std::function<void(const biaxial_result&, const std::string& directory)>;

    /// resuming: the folder holds a run to be continued; history.csv and timing.csv are left as
    /// they are until restore_state() (the checkpoint has been read and checked by then).
    biaxial_output(std::string directory, const biaxial_settings& settings, bool resuming = false)
        : dir_(std::move(directory)), settings_(settings) {
        std::filesystem::create_directories(dir_);
        if (!resuming) open_logs();
        std::filesystem::create_directories(dir_ + "/vtk");
        states_pvd_ = io::vtk_collection(dir_ + "/vtk/states.pvd");
    }

    /// A frame every `eps` of axial strain during shear (0: none), from O on.
    void set_frame_strain(double eps) {
        require_in_closed("frame_strain", eps, 0.0, settings_.max_strain);
        frame_strain_ = eps;
        if (eps > 0 && frames_.empty()) {
            std::filesystem::create_directories(dir_ + "/frames");
            particles_pvd_ = io::vtk_collection(dir_ + "/vtk/particles.pvd");
            contacts_pvd_ = io::vtk_collection(dir_ + "/vtk/contacts.pvd");
            bonds_pvd_ = io::vtk_collection(dir_ + "/vtk/bonds.pvd");
        }
    }
    [[nodiscard]] double frame_strain() const noexcept { return frame_strain_; }
    [[nodiscard]] std::size_t frames_written() const noexcept { return frames_.size(); }

    void set_picture_writer(picture_writer w) { pictures_ = std::move(w); }
    void set_chart_writer(chart_writer w) { charts_ = std::move(w); }
    /// States whose pictures are drawn (particle files are written for all).
    void set_picture_states(std::string states) { picture_states_ = std::move(states); }

    [[nodiscard]] const std::string& directory() const noexcept { return dir_; }

    /// The observer to hand to biaxial_test::run, chained to another for terminal output.
    biaxial_observer observer(biaxial_observer terminal = {}) {
        biaxial_observer o = terminal;
        o.sample = [this, terminal](const biaxial_sample& m, const biaxial_result& res) {
            write_row(m);
            if (terminal.sample) terminal.sample(m, res);
        };
        o.snapshot = [this](const specimen_snapshot& s, const biaxial_result&) {
            if (s.state == 'B') {
                peak_ = s;  // kept until the peak is known
                return;
            }
            if (s.state == 'O') mosaic_ = mosaic_at_start(s);
            write_snapshot(s);
            if (s.state == 'O' && frame_strain_ > 0) write_frame(s);  // frame 0
        };
        o.frame_strain = frame_strain_;
        o.frame = [this](const specimen_snapshot& s, const biaxial_result&) { write_frame(s); };  // no-op without frames
        o.increment = [this, terminal](const increment_record& r, const biaxial_result& res) {
            write_increment(r);
            if (terminal.increment) terminal.increment(r, res);
        };
        o.save = [this] { return save_state(); };
        o.restore = [this](std::string_view bytes, const biaxial_result& res) { restore_state(bytes, res); };
        return o;
    }

    /// The folder's state for a checkpoint: frames, mosaic, the peak snapshot held until the end,
    /// the ParaView indexes.
    [[nodiscard]] std::string save_state() const {
        archive_writer w;
        w(frame_strain_)(frames_)(mosaic_)(peak_)(states_pvd_)(particles_pvd_)(contacts_pvd_)(bonds_pvd_);
        return w.bytes();
    }

    /// Takes the state of save_state() back, and writes history.csv and timing.csv anew with the
    /// rows of `res` (a killed run may have written rows past its checkpoint).
    void restore_state(std::string_view bytes, const biaxial_result& res) {
        archive_reader ar(bytes, "checkpoint (result folder state)");
        double frame_strain = 0;
        ar(frame_strain);
        set_frame_strain(frame_strain);
        ar(frames_)(mosaic_)(peak_)(states_pvd_)(particles_pvd_)(contacts_pvd_)(bonds_pvd_);
        if (!ar.done()) ar.fail("bytes are left after the result folder's state");
        open_logs();
        for (const auto& m : res.history) write_row(m);
        for (const auto& r : res.increments) write_increment(r);
    }

    /// Disc colours of the deformation mosaic, assigned at O.
    [[nodiscard]] const std::vector<std::uint32_t>& mosaic() const noexcept { return mosaic_; }

    /// Writes the next frame of the series (VTK and CSV) and rewrites the indexes.
    void write_frame(const specimen_snapshot& s) {
        if (frame_strain_ <= 0) return;
        if (mosaic_.size() != s.x.size()) mosaic_ = mosaic_at_start(s);
        const std::size_t k = frames_.size();
        const std::string tag = fmt::format("{:04d}", k);
        write_vtk(s, tag);
        particles_pvd_.add(s.eps_a, fmt::format("particles_{}.vtp", tag));
        contacts_pvd_.add(s.eps_a, fmt::format("contacts_{}.vtp", tag));
        bonds_pvd_.add(s.eps_a, fmt::format("bonds_{}.vtp", tag));
        write_particles_csv(fmt::format("{}/frames/particles_{}.csv", dir_, tag), s);
        frames_.push_back(s.eps_a);
        std::string index = "frame,eps_a\n";
        for (std::size_t f = 0; f < frames_.size(); ++f) index += fmt::format("{},{:.17g}\n", f, frames_[f]);
        io::write_file_atomically(dir_ + "/frames/frames.csv", index);
    }

    /// Called once at the end: the peak snapshot, summary.json, charts.
    void finish(const biaxial_result& res) {
        if (peak_) write_snapshot(*peak_);
        summary(res).save(dir_ + "/summary.json");
        if (charts_) charts_(res, dir_);
    }

    [[nodiscard]] io::json_object summary(const biaxial_result& res) const {
        const auto& s = settings_;
        io::json_object inputs;
        inputs.number("temperature", s.temperature)
            .number("water_pressure", s.water_pressure)
            .number("confining", s.confining)
            .number("rho_star", s.rho_star)
            .string("phase", to_string(s.phase))
            .boolean("bonds", s.bonds)
            .string("side_boundary", to_string(s.sides))
            .number("strain_rate", s.strain_rate)
            .string("loading", to_string(s.loading))
            .number("strain_increment", s.equilibrium.increment)
            .number("max_increment", s.equilibrium.max_increment)
            .string("move", to_string(s.equilibrium.move))
            .number("tolerance", s.equilibrium.tolerance)
            .number("side_tolerance", s.equilibrium.side_tolerance)
            .number("platen_rate", s.equilibrium.platen_rate)
            .number("quiet_share", s.equilibrium.quiet_share)
            .integer("max_relax_steps", s.equilibrium.max_relax_steps)
            .number("max_strain", s.max_strain)
            .number("density_scaling", s.time_step.density_scaling)
            .string("dt_mode", s.time_step.mode == time_step_mode::automatic ? "auto" : "fixed")
            .number("dt_safety", s.time_step.safety)
            .integer("seed", (long long)s.specimen.seed)
            .number("width", s.specimen.width)
            .number("height", s.specimen.height)
            .number("target_void_ratio", s.specimen.void_ratio)
            .number("l_cr", s.l_cr)
            .number("l_min", s.l_min < 0 ? 0.1 * s.l_cr : s.l_min)
            .string("post_failure", contact::to_string(s.post_failure))
            .string("thickness", contact::to_string(s.thickness))
            .string("bond_order", to_string(s.order))
            .number("ramp_strain", s.ramp_strain)
            .number("kn_p", s.particle.kn)
            .number("ks_p", s.particle.ks)
            .number("mu_p", s.particle.mu)
            .number("beta_p", s.rolling_beta)
            .integer("threads", s.threads)
            .string("packing_file", s.packing_file);
        std::vector<double> state_eps, state_q;
        std::string state_names;
        for (const auto& m : res.states) {
            state_names += m.name;
            state_eps.push_back(m.eps_a);
            state_q.push_back(m.q);
        }
        io::json_object j;
        j.number("peak_q", res.peak_q)
            .number("eps_a_at_peak", res.eps_a_at_peak)
            .boolean("peak_in_ramp", res.peak_in_ramp)
            .number("residual_q", res.residual_q)
            .number("residual_q_std", res.residual_q_std)
            .number("residual_from", res.residual_from)
            .integer("bonds_initial", res.bonds_initial)
            .integer("bonds_intact_end", res.history.empty() ? 0 : res.history.back().bonds_intact)
            .number("S_MH", res.saturation)
            .number("void_ratio", res.void_ratio)
            .number("generation_void_ratio", res.generation_void_ratio)
            .numbers("layer_void_ratios", res.layer_void_ratios)
            .integer("particles", (long long)res.particles)
            .number("dt", res.dt)
            .number("dt_crit", res.dt_crit)
            .integer("steps", res.steps)
            .integer("consolidation_steps", res.consolidation_steps)
            .integer("increments", (long long)res.increments.size())
            .integer("relax_steps", res.relax_steps())
            .integer("capped_increments", res.capped_increments())
            .number("consolidation_error", res.consolidation_error)
            .number("consolidation_error_top", res.consolidation_error_top)
            .number("consolidation_error_bottom", res.consolidation_error_bottom)
            .number("consolidation_unbalanced_ratio", res.consolidation_unbalanced)
            .number("wall_seconds", res.wall_seconds)
            .number("inertial_number", res.inertial_number)
            .number("inertial_number_source", res.inertial_number_source)
            .number("bond_stiffness_min", res.bond_stiffness_min)
            .number("bond_stiffness_max", res.bond_stiffness_max)
            .number("hydrate_L", res.hydrate.L)
            .number("hydrate_E", res.hydrate.E)
            .number("hydrate_sigma_c", res.hydrate.sigma_c)
            .number("hydrate_sigma_t", res.hydrate.sigma_t)
            .string("states", state_names)
            .numbers("states_eps_a", state_eps)
            .numbers("states_q", state_q);
        if (!res.history.empty()) {
            const auto& last = res.history.back();
            j.integer("broken_tension", last.broken[0])
                .integer("broken_compression", last.broken[1])
                .integer("broken_shear_tension", last.broken[2])
                .integer("broken_shear_compression", last.broken[3])
                .number("final_eps_v", last.eps_v);
        }
        j.object("inputs", inputs);
        return j;
    }

private:
    std::string dir_;
    biaxial_settings settings_;
    std::unique_ptr<io::csv_log> history_, timing_, increments_;
    std::optional<specimen_snapshot> peak_;
    picture_writer pictures_;
    chart_writer charts_;
    std::string picture_states_ = "OBE";
    double frame_strain_ = 0;
    std::vector<double> frames_;  // eps_a of each frame written
    std::vector<std::uint32_t> mosaic_;
    io::vtk_collection states_pvd_, particles_pvd_, contacts_pvd_, bonds_pvd_;

    void open_logs() {
        history_ = std::make_unique<io::csv_log>(
            dir_ + "/history.csv",
            std::vector<std::string>{"step", "time", "eps_a", "sigma_1", "sigma_3", "q", "eps_v", "bonds_intact",
                                     "broken_tension", "broken_compression", "broken_shear_tension",
                                     "broken_shear_compression", "breakage_rate", "unbalanced_ratio",
                                     "kinetic_energy", "dt"});
        timing_ = std::make_unique<io::csv_log>(dir_ + "/timing.csv",
                                                std::vector<std::string>{"step", "eps_a", "wall_seconds"});
        if (settings_.loading == loading_choice::equilibrium)
            increments_ = std::make_unique<io::csv_log>(
                dir_ + "/increments.csv",
                std::vector<std::string>{"eps_begin", "eps_end", "step_begin", "move_steps", "relax_steps", "broken",
                                         "unbalanced_ratio", "side_unbalance", "capped", "steps_below_1e-2",
                                         "steps_below_1e-3", "steps_below_tolerance"});
    }

    void write_increment(const increment_record& r) {
        if (!increments_) return;
        increments_->row({r.eps_begin, r.eps_end, double(r.step_begin), double(r.move_steps), double(r.relax_steps),
                          double(r.broken), r.error.unbalanced, r.error.sides, double(r.capped),
                          double(r.steps_below[0]), double(r.steps_below[1]), double(r.steps_below[2])});
    }

    void write_row(const biaxial_sample& m) {
        history_->row({double(m.step), m.time, m.eps_a, m.sigma_1, m.sigma_3, m.q, m.eps_v, double(m.bonds_intact),
                       double(m.broken[0]), double(m.broken[1]), double(m.broken[2]), double(m.broken[3]),
                       m.breakage_rate, m.unbalanced_ratio, m.kinetic_energy, m.dt});
        timing_->row({double(m.step), m.eps_a, m.wall_seconds});
    }

    static void write_particles_csv(const std::string& path, const specimen_snapshot& s) {
        std::string text = "x,y,r,rotation\n";
        auto out = std::back_inserter(text);
        for (std::size_t k = 0; k < s.x.size(); ++k)
            fmt::format_to(out, "{:.17g},{:.17g},{:.17g},{:.17g}\n", s.x[k], s.y[k], s.r[k], s.rotation[k]);
        io::write_file_atomically(path, text);
    }

    /// vtk/particles_<tag>.vtp, contacts_<tag>.vtp, bonds_<tag>.vtp.
    void write_vtk(const specimen_snapshot& s, const std::string& tag) const {
        const std::string base = dir_ + "/vtk/";
        io::vtk_discs d;
        d.x = s.x;
        d.y = s.y;
        d.r = s.r;
        d.rotation = s.rotation;
        if (s.vx.size() == s.x.size()) d.vx = s.vx, d.vy = s.vy, d.w = s.w;
        if (mosaic_.size() == s.x.size()) d.colour = mosaic_;
        io::write_vtk_discs(fmt::format("{}particles_{}.vtp", base, tag), d);
        std::vector<double> fn, fs;
        for (const auto& f : s.contact_forces) fn.push_back(f[0]), fs.push_back(f[1]);
        io::write_vtk_links(fmt::format("{}contacts_{}.vtp", base, tag), s.x, s.y, s.contact_pairs,
                            {{"fn", fn}, {"fs", fs}});
        std::vector<double> intact, mode;
        for (auto m : s.bond_modes) intact.push_back(m == 0 ? 1.0 : 0.0), mode.push_back(double(m));
        io::write_vtk_links(fmt::format("{}bonds_{}.vtp", base, tag), s.x, s.y, s.bond_pairs,
                            {{"intact", intact, 1, true}, {"failure_mode", mode, 1, true}});
    }

    template <std::size_t N>
    static void write_rows(const std::string& path, const char* header, const std::vector<std::array<double, N>>& rows) {
        std::string text = fmt::format("{}\n", header);
        auto out = std::back_inserter(text);
        for (const auto& row : rows) {
            for (std::size_t k = 0; k < N; ++k) fmt::format_to(out, "{}{:.17g}", k ? "," : "", row[k]);
            text += '\n';
        }
        io::write_file_atomically(path, text);
    }

    /// Centres of each force-carrying pair with its normal and shear force: the full contact force,
    /// which the average stress of spec section 9 needs (force on i = -fn n + fs t, t = (-n_y, n_x)),
    /// then the pair's disc indices (rows of particles_<S>.csv, from 0), so a reader never has to
    /// match discs by coordinates. The index columns come last: older readers read the first six.
    static std::vector<std::array<double, 8>> contact_rows(const specimen_snapshot& s) {
        std::vector<std::array<double, 8>> rows;
        rows.reserve(s.contact_pairs.size());
        for (std::size_t k = 0; k < s.contact_pairs.size(); ++k) {
            const auto [i, j] = s.contact_pairs[k];
            rows.push_back({s.x[i], s.y[i], s.x[j], s.y[j], s.contact_forces[k][0], s.contact_forces[k][1], double(i),
                            double(j)});
        }
        return rows;
    }

    void write_snapshot(const specimen_snapshot& s) {
        write_particles_csv(fmt::format("{}/particles_{}.csv", dir_, s.state), s);
        write_vtk(s, std::string(1, s.state));
        states_pvd_.add(s.eps_a, fmt::format("particles_{}.vtp", s.state));
        write_rows(fmt::format("{}/broken_bonds_{}.csv", dir_, s.state), "x,y,mode", s.broken_bonds);
        write_rows(fmt::format("{}/contacts_{}.csv", dir_, s.state), "x_i,y_i,x_j,y_j,fn,fs,i,j", contact_rows(s));
        if (pictures_ && picture_states_.find(s.state) != std::string::npos) pictures_(s, dir_);
    }
};

}  // namespace mhbs::protocol
