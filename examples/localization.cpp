// localization: shear bands of a finished biaxial test. Reads the result folder (particles_<S>.csv,
// broken_bonds_<S>.csv, contacts_<S>.csv, summary.json), computes fields on a grid of measurement
// circles for every saved state after O, since O and since the previous state, detects the bands of
// each criterion of spec section 9 (deformation, stress, bond breakage, APR), and writes the fields
// (CSV), pictures (SVG + PNG) and bands.json (per state and criterion: inclination, thickness in
// D50, per band; the average over the criteria; the band type). Then the evolution inside and
// outside the band (measure/band_evolution.hpp): void ratio and Omega against eps_a in circles placed
// in and beside the band found at E (or given with --circle), over the frame series frames/ (or the
// named states when the run wrote no frames): band_evolution.csv and band_evolution.png.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "common/arguments.hpp"
#include "common/run_main.hpp"
#include "mhbs/io/chart.hpp"
#include "mhbs/io/json_object.hpp"
#include "mhbs/measure/band_membership.hpp"
#include "mhbs/io/png.hpp"
#include "mhbs/io/specimen_picture.hpp"
#include "mhbs/measure/band_evolution.hpp"
#include "mhbs/measure/band_profile.hpp"
#include "mhbs/measure/field_pictures.hpp"
#include "mhbs/measure/localization.hpp"
#include "mhbs/measure/result_folder.hpp"

namespace {

using mhbs_examples::arguments;
using mhbs_examples::usage_error;
namespace m = mhbs::measure;
namespace fs = std::filesystem;

arguments make_arguments() {
    return arguments(
        "localization",
        "Shear-band analysis of a finished biaxial result folder (mhbs): fields on a grid of measurement circles,\n"
        "band inclination and thickness from four criteria, the band type; CSV, SVG/PNG pictures, bands.json.",
        {
            {"in", "DIR", "a finished biaxial result folder (required)", false},
            {"out", "DIR", "where to write (default DIR/localization)", false},
            {"circle-radius", "m", "radius of the measurement circles (default 3 D50)", false},
            {"grid", "NxM", "N columns x M rows of circles (default: cells of one D50)", false},
            {"states", "LETTERS", "states to analyse, among ABCDE (default: all saved)", false},
            {"circle", "x,y,r[,in|out][;...]",
             "evolution circles at the reference state (m; default: placed in and beside the band found at E)", false},
            {"evolution-circles", "N", "automatic circles per band inside it, and as many outside (1-50; default 3)", false},
            {"evolution-radius", "m", "radius of the automatic circles (default: half the band thickness, 2-3 D50)", false},
            {"fixed-circles", "", "evolution circles stay in place (default: they follow their discs)", true},
            {"no-png", "", "SVG only", true},
        });
}

std::pair<int, int> parse_grid(const std::string& s) {
    const auto x = s.find_first_of("xX");
    if (x == std::string::npos) throw usage_error(fmt::format("--grid expects NxM, got '{}'", s));
    char* e1 = nullptr;
    char* e2 = nullptr;
    const std::string a = s.substr(0, x), b = s.substr(x + 1);
    const long n = std::strtol(a.c_str(), &e1, 10), mm = std::strtol(b.c_str(), &e2, 10);
    if (a.empty() || b.empty() || *e1 || *e2 || n < 3 || mm < 3 || n > 2000 || mm > 2000)
        throw usage_error(fmt::format("--grid expects NxM with 3 <= N, M <= 2000, got '{}'", s));
    return {int(n), int(mm)};
}

struct state_info {
    char name;
    double eps_a;
};

/// Saved states in the order they were reached (summary.json), O first; throws when O was not saved.
std::vector<state_info> saved_states(const std::string& dir, std::vector<std::string>& notes) {
    std::vector<state_info> out;
    try {
        const auto s = m::read_biaxial_summary(dir);
        for (std::size_t k = 0; k < s.states.size(); ++k)
            if (m::has_state(dir, s.states[k]))
                out.push_back({s.states[k], k < s.states_eps_a.size() ? s.states_eps_a[k] : double(k)});
    } catch (const mhbs::invalid_parameter& e) {
        notes.push_back(fmt::format("summary.json not usable ({}); states taken in the order O A B C D E", e.what()));
    }
    if (out.empty())
        for (char c : std::string("OABCDE"))
            if (m::has_state(dir, c)) out.push_back({c, double(out.size())});
    std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.eps_a < b.eps_a; });
    if (out.empty() || out.front().name != 'O')
        throw mhbs::invalid_parameter("--in", fmt::format("'{}' has no particles_O.csv (state O, start of shear)", dir));
    return out;
}

mhbs::io::json_object band_json(const m::band& b) {
    mhbs::io::json_object j;
    j.number("inclination_deg", b.inclination_deg)
        .number("angle_deg", b.angle_deg)
        .number("thickness_d50", b.thickness_d50)
        .number("thickness_m", b.thickness)
        .number("contrast", b.contrast)
        .number("length_m", b.length)
        .numbers("start", {b.start_x, b.start_y})
        .numbers("end", {b.end_x, b.end_y})
        .boolean("reaches_bottom", b.reaches_bottom)
        .boolean("reaches_top", b.reaches_top);
    return j;
}

/// Band centre line and edges as polylines for the mosaic picture.
void add_band_lines(mhbs::io::specimen_view& v, const std::vector<m::band>& bands) {
    for (const auto& b : bands)
        if (const auto o = m::band_edges(b))
            for (const auto& l : {o->lower, o->centre, o->upper}) v.polylines.push_back({{l.x0, l.y0}, {l.x1, l.y1}});
}

/// --circle "x,y,r[,in|out];...": circles in metres; in/out given or, when omitted, from the bands.
struct user_circle {
    m::measurement_circle circle;
    int side = -1;  // 1 inside, 0 outside, -1 from the bands
};

std::vector<user_circle> parse_circles(const std::string& text) {
    std::vector<user_circle> out;
    std::size_t from = 0;
    while (from <= text.size()) {
        const std::size_t end = std::min(text.find(';', from), text.size());
        const std::string item = text.substr(from, end - from);
        from = end + 1;
        if (item.find_first_not_of(" ") == std::string::npos) continue;
        std::vector<std::string> parts;
        std::size_t a = 0;
        while (true) {
            const std::size_t c = item.find(',', a);
            parts.push_back(item.substr(a, c == std::string::npos ? std::string::npos : c - a));
            if (c == std::string::npos) break;
            a = c + 1;
        }
        if (parts.size() < 3 || parts.size() > 4)
            throw usage_error(fmt::format("--circle expects x,y,r[,in|out] (metres), got '{}'", item));
        double v[3];
        for (int k = 0; k < 3; ++k) {
            char* e = nullptr;
            v[k] = std::strtod(parts[std::size_t(k)].c_str(), &e);
            if (e == parts[std::size_t(k)].c_str() || *e != '\0' || !std::isfinite(v[k]))
                throw usage_error(fmt::format("--circle: '{}' in '{}' is not a number", parts[std::size_t(k)], item));
        }
        if (!(v[2] > 0)) throw mhbs::invalid_parameter("--circle radius", v[2], "> 0 (m)");
        user_circle u{{v[0], v[1], v[2]}, -1};
        if (parts.size() == 4) {
            if (parts[3] == "in") u.side = 1;
            else if (parts[3] == "out") u.side = 0;
            else throw usage_error(fmt::format("--circle: side must be 'in' or 'out', got '{}'", parts[3]));
        }
        out.push_back(u);
    }
    if (out.empty()) throw usage_error("--circle expects at least one x,y,r");
    return out;
}

/// Two charts one above the other in one SVG (chart.hpp draws one per document).
void write_two_panels(const mhbs::io::chart& top, const mhbs::io::chart& bottom, const std::string& svg) {
    constexpr int width = 900, height = 430;
    mhbs::io::svg_canvas cv(width, 2 * height);
    int k = 0;
    for (const auto* c : {&top, &bottom}) {
        const std::string part = fmt::format("{}.panel{}.svg", svg, k);
        mhbs::io::write_chart_svg(*c, part, width, height);
        std::ifstream file(part, std::ios::binary);
        std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
        file.close();
        fs::remove(part);
        // Both panels name their clip path "plot-area"; ids must be unique in one document.
        for (std::size_t at = text.find("plot-area"); at != std::string::npos; at = text.find("plot-area", at + 12))
            text.replace(at, 9, fmt::format("plot-area{}", k));
        cv.raw(fmt::format("<g transform=\"translate(0,{})\">\n", k * height));
        cv.raw(text);
        cv.raw("</g>\n");
        ++k;
    }
    cv.save(svg);
}

/// The command line, checked.
struct options {
    std::string in, out;
    std::string only;                              // --states: the letters of the states to analyse
    std::optional<std::pair<int, int>> grid_size;  // --grid; default: cells of one D50
    std::optional<double> circle_radius;           // --circle-radius; default 3 D50
    std::vector<user_circle> user_circles;         // --circle; default: placed in and beside the band
    int per_band = 3;
    double evolution_radius = 0;  // 0: from the band thickness
    bool follow_material = true;
    bool png = true;
};

/// Parses and checks the command line before any file is read: usage_error or mhbs::invalid_parameter
/// (exit 2). Nothing when --help printed the usage.
std::optional<options> parse_options(int argc, char** argv) {
    arguments args = make_arguments();
    args.parse(argc, argv);
    if (args.help()) {
        fmt::print("{}", args.usage());
        return std::nullopt;
    }
    if (!args.has("in")) throw usage_error("--in DIR is required (a finished biaxial result folder)");
    options o;
    o.in = args.text("in", "");
    o.out = args.text("out", o.in + "/localization");
    if (args.has("grid")) o.grid_size = parse_grid(args.text("grid", ""));
    o.only = args.text("states", "ABCDE");
    if (args.has("circle-radius")) {
        o.circle_radius = args.number("circle-radius", 0);
        if (!(*o.circle_radius > 0)) throw usage_error("--circle-radius must be positive (m)");
    }
    if (args.has("circle")) o.user_circles = parse_circles(args.text("circle", ""));
    const auto n = args.integer("evolution-circles", 3);
    mhbs::require_in_closed("--evolution-circles", double(n), 1, 50);
    o.per_band = int(n);
    o.evolution_radius = args.number("evolution-radius", 0.0);
    if (args.has("evolution-radius")) mhbs::require_positive("--evolution-radius", o.evolution_radius);
    o.follow_material = !args.has("fixed-circles");
    o.png = !args.has("no-png");
    return o;
}

/// The output folder and the files written into it (their count ends the report; bands.json aside).
struct output_folder {
    std::string dir;
    bool png = true;
    std::vector<std::string> files{};

    [[nodiscard]] std::string path(const std::string& name) const { return fmt::format("{}/{}", dir, name); }

    /// Writes `name` with `write(path)` and lists it.
    template <class Write>
    void data(const std::string& name, const Write& write) {
        write(path(name));
        files.push_back(name);
    }

    /// Writes <name>.svg with `write(path)`, its PNG (unless --no-png), and lists the SVG.
    template <class Write>
    void picture(const std::string& name, const Write& write) {
        const std::string svg = path(name + ".svg");
        write(svg);
        if (png) mhbs::io::svg_to_png(svg, svg.substr(0, svg.size() - 4) + ".png");
        files.push_back(name + ".svg");
    }
};

/// The saved states, read once.
struct saved_run {
    std::vector<state_info> states;  // O first
    std::map<char, m::disc_state> disc;
    std::map<char, std::vector<m::broken_bond>> bonds;
    std::map<char, bool> bonds_ok;  // false: no broken_bonds_<S>.csv
    double d50 = 0;                 // at O
};

/// Particles and broken bonds of every saved state.
saved_run read_states(const std::string& in, const std::vector<state_info>& states) {
    saved_run run;
    run.states = states;
    for (const auto& s : states) {
        run.disc[s.name] = m::read_disc_state(in, s.name);
        bool ok = false;
        run.bonds[s.name] = m::read_broken_bonds(in, s.name, &ok);
        run.bonds_ok[s.name] = ok;
    }
    run.d50 = m::median_diameter(run.disc.at('O'));
    return run;
}

/// The bands.json notes on what the fields are made of.
void add_method_notes(const std::string& in, const saved_run& run, std::vector<std::string>& notes) {
    if (!run.bonds_ok.at('O'))
        notes.push_back("no broken_bonds_<S>.csv in the folder: the bond breakage criterion is skipped");
    const bool all_with_shear = std::all_of(run.states.begin(), run.states.end(), [&](const auto& s) {
        return m::contact_forces_have_shear(in, s.name);
    });
    notes.push_back(all_with_shear
                        ? "stress field from contacts_<S>.csv: normal and shear contact forces (spec section 9); the "
                          "stress criterion reads the principal direction of its symmetric part"
                        : "stress field from contacts_<S>.csv: this folder predates the saved shear forces, so the tensor "
                          "is that of the normal forces alone; the stress criterion reads its principal direction");
    notes.push_back("APR field: pure rotation over the interval (Omega of the interval, rad), from rotation and "
                    "branch-angle increments between the saved states on the geometric contacts of the later state");
    notes.push_back("deformation: displacement since the reference state averaged per circle, engineering shear "
                    "strain of its gradient");
    notes.push_back("D50 by number (median diameter), as the biaxial test uses");
}

/// A state S and what the intervals ending at it share: its circles, contacts and contact forces.
struct analysed_state {
    char name = 0;
    double eps_a = 0;
    const m::disc_state& now;
    m::specimen_outline outline{};
    m::grid_layout grid{};
    std::vector<std::array<std::uint32_t, 2>> pairs{};
    std::vector<m::saved_contact_force> forces{};
    bool forces_ok = false, forces_with_shear = false;
};

/// The circles (--grid, radius), geometric contacts and contact forces at state `s`.
analysed_state open_state(const options& opt, const saved_run& run, const state_info& s, double radius) {
    const auto& now = run.disc.at(s.name);
    analysed_state a{.name = s.name, .eps_a = s.eps_a, .now = now, .outline = m::outline_of(now, run.d50)};
    a.grid = m::localization_grid(a.outline, opt.grid_size ? opt.grid_size->first : 0,
                                  opt.grid_size ? opt.grid_size->second : 0, run.d50, radius);
    a.pairs = m::geometric_contacts(now);
    a.forces = m::read_contact_forces(opt.in, s.name, &a.forces_ok, &a.forces_with_shear);
    return a;
}

/// The bands of one interval R..S per criterion, and its bands.json entry.
struct interval_bands {
    mhbs::io::json_object json;
    std::map<m::band_criterion, m::band_analysis> per;
    std::map<m::band_criterion, m::scalar_field> fields;

    [[nodiscard]] std::vector<m::band> bands_of(m::band_criterion c) const {
        auto it = per.find(c);
        return it == per.end() ? std::vector<m::band>{} : it->second.bands;
    }
};

/// The average over the criteria: its bands.json entry and table line.
mhbs::io::json_object average_json(const std::vector<std::pair<std::string, m::band_analysis>>& found, char S, char R) {
    const auto avg = m::average_bands(found);
    mhbs::io::json_object aj;
    aj.integer("type", avg.type).integer("band_count", (long long)avg.bands.size());
    std::string line;
    for (std::size_t b = 0; b < avg.bands.size(); ++b) {
        const auto& a = avg.bands[b];
        std::string names;
        for (const auto& n : a.names) names += (names.empty() ? "" : ",") + n;
        mhbs::io::json_object bj;
        bj.number("inclination_deg", a.inclination_deg)
            .number("angle_deg", a.angle_deg)
            .number("thickness_d50", a.thickness_d50)
            .number("inclination_spread_deg", a.inclination_spread)
            .number("thickness_spread_d50", a.thickness_spread_d50)
            .integer("criteria", a.criteria)
            .string("criteria_names", names);
        aj.object(fmt::format("band_{}", b + 1), bj);
        line += fmt::format("  {:5.1f} deg {:5.2f} D50 ({} criteria)", a.inclination_deg, a.thickness_d50, a.criteria);
    }
    fmt::print("{:<6} {:<8} {:<14} {:>6} {}\n", S, R, "average", avg.type, line.empty() ? "  no band" : line);
    return aj;
}

/// Detects the bands of every criterion on the fields of R..S, printing a table line each.
interval_bands detect_interval_bands(const m::field_set& f, const m::localization_sources& src, const analysed_state& s,
                                     char R, bool have_bonds, const m::band_options& bo) {
    const char S = s.name;
    interval_bands out;
    std::vector<std::pair<std::string, m::band_analysis>> found;
    for (auto c : m::band_criteria) {
        mhbs::io::json_object cj;
        const auto field = m::criterion_field(f, c, src);
        if (!field) {
            cj.boolean("available", false);
            if (c == m::band_criterion::stress)
                cj.string("note", s.forces_ok ? "contacts file has no force-carrying contacts at this state"
                                              : "no contacts_<S>.csv (no forces saved)");
            else if (c == m::band_criterion::bond_breakage)
                cj.string("note", have_bonds ? "no bond broke in this interval" : "no broken_bonds_<S>.csv");
            out.json.object(m::criterion_name(c), cj);
            fmt::print("{:<6} {:<8} {:<14} {:>6}  not available\n", S, R, m::criterion_name(c), "-");
            continue;
        }
        auto an = m::detect_bands(*field, bo);
        cj.boolean("available", true).integer("type", an.type).integer("band_count", (long long)an.bands.size())
            .number("background", an.background);
        if (c == m::band_criterion::bond_breakage) cj.integer("broken_bonds", (long long)src.broken_bonds);
        if (c == m::band_criterion::stress)
            cj.integer("contacts", (long long)src.contacts_matched)
                .integer("contacts_unmatched", (long long)src.contacts_unmatched)
                .string("note", s.forces_with_shear ? "normal and shear forces" : "normal forces only");
        std::string line;
        for (std::size_t b = 0; b < an.bands.size(); ++b) {
            cj.object(fmt::format("band_{}", b + 1), band_json(an.bands[b]));
            line += fmt::format("  {:5.1f} deg {:5.2f} D50{}", an.bands[b].inclination_deg, an.bands[b].thickness_d50,
                                an.bands[b].reaches_bottom || an.bands[b].reaches_top ? " (platen)" : "");
        }
        fmt::print("{:<6} {:<8} {:<14} {:>6}  {}\n", S, R, m::criterion_name(c), an.type,
                   line.empty() ? "no band" : line);
        out.json.object(m::criterion_name(c), cj);
        found.emplace_back(m::criterion_name(c), an);
        out.per[c] = std::move(an);
        out.fields[c] = *field;
    }
    out.json.object("average", average_json(found, S, R));
    return out;
}

/// Every field across each deformation band: how the band differs from its sides.
void write_band_profiles(const m::field_set& f, const interval_bands& ib, const std::string& tag, double d50,
                         output_folder& folder) {
    if (!ib.per.count(m::band_criterion::deformation)) return;
    const auto& bands = ib.per.at(m::band_criterion::deformation).bands;
    for (std::size_t b = 0; b < bands.size(); ++b) {
        const auto profile = m::band_profile(f, &ib.fields.at(m::band_criterion::deformation), bands[b], d50, 20 * d50);
        folder.data(fmt::format("profile_{}_band{}.csv", tag, b + 1),
                    [&](const std::string& path) { m::write_band_profile_csv(profile, d50, path); });
    }
}

/// The pictures of R..S: shear strain, APR, displacement arrows and, since O, void ratio, bond
/// breakage, principal stresses and the deformation pattern (`mosaic`: colours assigned at O).
void draw_interval(const analysed_state& s, const m::disc_state& ref, char R, const m::field_set& f,
                   const interval_bands& ib, const std::vector<std::uint32_t>& mosaic, double d50,
                   output_folder& folder) {
    const char S = s.name;
    const auto& now = s.now;
    const std::string tag = fmt::format("{}_since_{}", S, R);
    const m::disc_layer discs{now.x, now.y, now.r};
    // Writes <tag>_<kind>.svg with `write(path)`, its PNG, and lists it.
    auto save = [&](const std::string& kind, const auto& write) {
        folder.picture(fmt::format("{}_{}", tag, kind), write);
    };
    auto map = [&](const m::scalar_field& field, const std::string& kind, const std::string& title,
                   const std::string& unit, m::colour_scale scale, std::vector<m::band> bands) {
        m::field_picture p;
        p.title = title;
        p.unit = unit;
        p.scale = scale;
        p.discs = discs;
        p.bands = std::move(bands);
        save(kind, [&](const std::string& svg) { m::write_field_map_svg(field, p, svg); });
    };
    const std::string when = fmt::format("state {} ({:.2f} %) since {}", S, 100 * s.eps_a, R);
    map(ib.fields.at(m::band_criterion::deformation), "shear_strain", "Shear strain, " + when, "gamma",
        m::colour_scale::sequential, ib.bands_of(m::band_criterion::deformation));
    map(f.field(f.apr), "apr", "Pure rotation (APR over the interval), " + when, "rad", m::colour_scale::diverging,
        ib.bands_of(m::band_criterion::apr));
    {
        // Particle velocity as displacement over the interval (spec section 9), one arrow
        // per circle of a coarser grid (cells of 4 D50) so the arrows can be read.
        const auto coarse = m::localization_grid(s.outline, 0, 0, 4 * d50, 2 * d50);
        m::localization_sources unused;
        const auto cf = m::localization_fields(coarse, ref, now, s.outline, s.pairs, nullptr, nullptr, nullptr, unused);
        m::field_picture p;
        p.title = "Displacement (mean per circle), " + when;
        p.unit = "m over the interval";
        p.discs = discs;
        p.bands = ib.bands_of(m::band_criterion::deformation);
        save("velocity", [&](const std::string& svg) { m::write_velocity_arrows_svg(cf, p, svg); });
    }
    if (R != 'O') return;
    map(f.field(f.void_ratio), "void_ratio", fmt::format("Void ratio, state {} ({:.2f} %)", S, 100 * s.eps_a), "e",
        m::colour_scale::sequential, ib.bands_of(m::band_criterion::deformation));
    if (ib.per.count(m::band_criterion::bond_breakage))
        map(f.field(f.breakage_density), "bond_breakage", "Bond breakage density, " + when, "1/m^2",
            m::colour_scale::sequential, ib.bands_of(m::band_criterion::bond_breakage));
    if (ib.per.count(m::band_criterion::stress)) {
        m::field_picture p;
        p.title = fmt::format("Principal stresses ({}), state {} ({:.2f} %)",
                              s.forces_with_shear ? "contact forces" : "normal forces only", S, 100 * s.eps_a);
        p.discs = discs;
        p.bands = ib.bands_of(m::band_criterion::stress);
        save("stress_crosses", [&](const std::string& svg) { m::write_stress_crosses_svg(f, p, svg); });
    }
    // Deformation pattern: mosaic assigned at O, drawn at S, with the deformation bands.
    mhbs::io::specimen_view v;
    v.x = now.x;
    v.y = now.y;
    v.r = now.r;
    v.colour_index = mosaic;
    add_band_lines(v, ib.bands_of(m::band_criterion::deformation));
    v.title = fmt::format("Deformation pattern, state {} ({:.2f} %), deformation bands", S, 100 * s.eps_a);
    save("mosaic", [&](const std::string& svg) { mhbs::io::write_specimen_svg(v, svg); });
}

using bands_per_state = std::map<char, std::vector<m::band>>;

/// What the analysis of the states hands on: bands.json "results", and the bands the later steps use.
struct state_results {
    mhbs::io::json_object by_state;
    bands_per_state band_since_o;  // per state: deformation bands (APR if none)
};

/// Every analysed state since O and since the previous state: fields (CSV), the bands of each
/// criterion (table on stdout, bands.json), profiles across the bands, pictures.
state_results analyse_states(const options& opt, const saved_run& run, double radius, output_folder& folder) {
    const double d50 = run.d50;
    // Mosaic blocks about 4 D50, assigned at O.
    const auto& O = run.disc.at('O');
    const auto outline_O = m::outline_of(O, d50);
    const double block = 4 * d50;
    const auto mosaic = mhbs::io::mosaic_colours(
        O.x, O.y, outline_O.x0(), outline_O.bottom, outline_O.x1(), outline_O.top,
        std::max(2, int(std::lround((outline_O.x1() - outline_O.x0()) / block))),
        std::max(2, int(std::lround((outline_O.top - outline_O.bottom) / block))));

    m::band_options bo;
    bo.d50 = d50;
    bo.max_bands = 2;

    state_results out;
    fmt::print("{:<6} {:<8} {:<14} {:>6}  {}\n", "state", "since", "criterion", "type", "bands (inclination deg, thickness D50)");
    for (std::size_t si = 1; si < run.states.size(); ++si) {
        const char S = run.states[si].name;
        if (opt.only.find(S) == std::string::npos) continue;
        const auto s = open_state(opt, run, run.states[si], radius);

        std::vector<char> refs{'O'};
        if (run.states[si - 1].name != 'O') refs.push_back(run.states[si - 1].name);
        mhbs::io::json_object state_json;
        state_json.number("eps_a", s.eps_a)
            .numbers("grid", {double(s.grid.nx), double(s.grid.ny)})
            .number("spacing_m", s.grid.spacing)
            .integer("geometric_contacts", (long long)s.pairs.size());
        for (char R : refs) {
            const auto& ref = run.disc.at(R);
            m::localization_sources src;
            const bool have_bonds = run.bonds_ok.at(R) && run.bonds_ok.at(S);
            const auto f = m::localization_fields(s.grid, ref, s.now, s.outline, s.pairs,
                                                  have_bonds ? &run.bonds.at(R) : nullptr,
                                                  have_bonds ? &run.bonds.at(S) : nullptr,
                                                  s.forces_ok ? &s.forces : nullptr, src);
            const std::string tag = fmt::format("{}_since_{}", S, R);
            folder.data(fmt::format("fields_{}.csv", tag),
                        [&](const std::string& path) { m::write_fields_csv(f, path); });

            const auto ib = detect_interval_bands(f, src, s, R, have_bonds, bo);
            state_json.object(fmt::format("since_{}", R), ib.json);
            if (R == 'O') {
                for (auto c : {m::band_criterion::deformation, m::band_criterion::apr})
                    if (ib.per.count(c) && !ib.per.at(c).bands.empty()) {
                        out.band_since_o[S] = ib.per.at(c).bands;
                        break;
                    }
            }
            write_band_profiles(f, ib, tag, d50, folder);
            draw_interval(s, ref, R, f, ib, mosaic, d50, folder);
        }
        out.by_state.object(std::string(1, S), state_json);
    }
    return out;
}

/// Spec section 10: the breakage after the peak concentrates in the band. Share of the bonds
/// broken since B that lie inside the bands of each later state (deformation, APR if none), and
/// the share of that state's discs the bands hold: breakage concentrates where the first exceeds
/// the second. From the states read once (read_states).
mhbs::io::json_object breakage_since_b(const saved_run& run, const bands_per_state& band_since_o) {
    mhbs::io::json_object share_json;
    const auto& states = run.states;
    if (std::none_of(states.begin(), states.end(), [](const auto& st) { return st.name == 'B'; }) ||
        !run.bonds_ok.at('B'))
        return share_json;
    const auto& at_b = run.bonds.at('B');
    for (const auto& st : states) {
        if (st.name == 'O' || st.name == 'A' || st.name == 'B' || !band_since_o.count(st.name)) continue;
        const auto& at_s = run.bonds.at(st.name);
        if (!run.bonds_ok.at(st.name) || at_s.size() < at_b.size()) continue;
        const auto& bands = band_since_o.at(st.name);
        const auto share = m::breakage_inside_bands(at_s, at_b.size(), bands);
        const auto& discs = run.disc.at(st.name);
        const auto held = m::points_inside_bands(discs.x, discs.y, bands);
        fmt::print("bonds broken from B to {}: {} of {} inside the band(s) of {} ({:.1f} %; the bands hold {:.1f} % of the discs)\n",
                   st.name, share.inside, share.total, st.name, 100 * share.fraction(), 100 * held.fraction());
        mhbs::io::json_object sj;
        sj.integer("broken_since_B", (long long)share.total)
            .integer("inside", (long long)share.inside)
            .number("fraction_inside", share.fraction())
            .number("discs_fraction_inside", held.fraction());
        share_json.object(std::string(1, st.name), sj);
    }
    return share_json;
}

/// The frames the evolution is measured on, and the one the circles are placed at.
struct evolution_series {
    std::vector<m::disc_frame> frames;
    std::string source;         // bands.json "frames"
    char ref_state = 0;         // 0: no state analysed
    std::size_t reference = 0;  // the frame closest to ref_state
};

/// frames/ when the run wrote a series, else the named states; the reference is the last analysed state.
evolution_series read_evolution_series(const options& opt, const saved_run& run) {
    evolution_series e;
    for (std::size_t si = 1; si < run.states.size(); ++si)  // the last (E if saved)
        if (opt.only.find(run.states[si].name) != std::string::npos) e.ref_state = run.states[si].name;
    e.frames = m::read_frame_series(opt.in);
    e.source = fmt::format("frames/ ({} frames)", e.frames.size());
    if (e.frames.size() < 2) {
        e.frames.clear();
        for (const auto& s : run.states) e.frames.push_back({s.eps_a, run.disc.at(s.name)});
        e.source = fmt::format("named states ({} frames; run biaxial with --frame-strain for a finer series)",
                               e.frames.size());
    }
    double ref_eps = e.frames.back().eps_a;
    for (const auto& s : run.states)
        if (s.name == e.ref_state) ref_eps = s.eps_a;
    for (std::size_t f = 1; f < e.frames.size(); ++f)
        if (std::abs(e.frames[f].eps_a - ref_eps) < std::abs(e.frames[e.reference].eps_a - ref_eps)) e.reference = f;
    return e;
}

/// The --circle circles (in or out from the bands when not said), else circles placed in and beside the bands.
std::vector<m::evolution_circle> evolution_circles(const options& opt, const std::vector<m::band>& bands,
                                                   const m::disc_state& at_reference, double d50) {
    std::vector<m::evolution_circle> circles;
    if (!opt.user_circles.empty()) {
        for (const auto& u : opt.user_circles)
            circles.push_back({u.circle, u.side >= 0 ? u.side == 1 : m::inside_bands(bands, u.circle.x, u.circle.y)});
        return circles;
    }
    m::circle_placement cp;
    cp.per_band = opt.per_band;
    cp.radius = opt.evolution_radius;
    cp.d50 = d50;
    return m::place_circles(bands, m::outline_of(at_reference, d50), cp);
}

/// Per side of the band (0 outside, 1 inside): the circles, and the sums of their first and last values.
struct side_sums {
    int count[2] = {0, 0};
    double start_e[2] = {0, 0}, end_e[2] = {0, 0}, end_w[2] = {0, 0};
};

/// band_evolution.svg: void ratio and Omega against eps_a, one line per circle.
side_sums chart_evolution(const std::vector<m::evolution_circle>& circles,
                          const std::vector<m::band_evolution_point>& rows, double reference_eps_a,
                          output_folder& folder) {
    mhbs::io::chart ce, co;
    ce.title = fmt::format("Void ratio in circles inside (red) and outside (blue) the band, placed at {:.2f} %",
                           100 * reference_eps_a);
    ce.x_label = co.x_label = "axial strain eps_a (%)";
    ce.y_label = "planar void ratio e";
    co.title = "Pure rotation value Omega (Eq. 15) in the same circles";
    co.y_label = "Omega (rad)";
    side_sums sums;
    bool named_in = false, named_out = false;
    for (std::size_t c = 0; c < circles.size(); ++c) {
        const bool inside = circles[c].inside;
        bool& named = inside ? named_in : named_out;
        mhbs::io::series se{named ? "" : (inside ? "inside the band" : "outside the band"), {}, {},
                            inside ? "#d62728" : "#1f77b4"};
        se.width = 1.6;
        named = true;
        mhbs::io::series so = se;
        for (const auto& r : rows)
            if (r.circle == c) {
                se.x.push_back(100 * r.eps_a);
                se.y.push_back(r.void_ratio);
                so.x.push_back(100 * r.eps_a);
                so.y.push_back(r.omega);
            }
        ce.lines.push_back(se);
        co.lines.push_back(so);
        const int side = inside ? 1 : 0;
        ++sums.count[side];
        sums.start_e[side] += se.y.front();
        sums.end_e[side] += se.y.back();
        sums.end_w[side] += so.y.back();
    }
    folder.picture("band_evolution", [&](const std::string& svg) { write_two_panels(ce, co, svg); });
    return sums;
}

/// Evolution inside and outside the band found at the last analysed state (E if saved):
/// band_evolution.csv and .svg, and bands.json "evolution".
mhbs::io::json_object evolution_in_and_out(const options& opt, const saved_run& run,
                                           const bands_per_state& band_since_o, output_folder& folder) {
    const auto series = read_evolution_series(opt, run);
    const auto& frames = series.frames;
    const std::size_t reference = series.reference;
    const char ref_state = series.ref_state;
    const std::vector<m::band> bands = ref_state && band_since_o.count(ref_state) ? band_since_o.at(ref_state)
                                                                                : std::vector<m::band>{};
    const auto circles = evolution_circles(opt, bands, frames[reference].discs, run.d50);
    mhbs::io::json_object evo_json;
    evo_json.string("frames", series.source)
        .string("reference_state", ref_state ? std::string(1, ref_state) : "")
        .number("reference_eps_a", frames[reference].eps_a)
        .string("circles_from", opt.user_circles.empty() ? "band at the reference state" : "--circle")
        .boolean("follow_material", opt.follow_material)
        .integer("circles", (long long)circles.size());
    if (circles.empty()) {
        evo_json.string("note", bands.empty() ? "no band found at the reference state: no circles placed (give --circle)"
                                              : "no circle fits inside the specimen");
        fmt::print("evolution: no circles ({})\n", bands.empty() ? "no band at the reference state" : "none fits");
        return evo_json;
    }
    m::band_evolution_options eo;
    eo.follow_material = opt.follow_material;
    const auto rows = m::band_evolution(frames, reference, circles, eo);
    folder.data("band_evolution.csv", [&](const std::string& path) { m::write_band_evolution_csv(rows, path); });
    const auto sums = chart_evolution(circles, rows, frames[reference].eps_a, folder);
    for (int side = 1; side >= 0; --side) {
        if (!sums.count[side]) continue;
        const double n = sums.count[side];
        const char* name = side ? "inside" : "outside";
        mhbs::io::json_object sj;
        sj.integer("circles", sums.count[side])
            .number("void_ratio_start", sums.start_e[side] / n)
            .number("void_ratio_end", sums.end_e[side] / n)
            .number("omega_end", sums.end_w[side] / n);
        evo_json.object(name, sj);
        fmt::print("evolution ({}, reference {:.2f} %): {} circles {}: void ratio {:.4f} -> {:.4f}, Omega at the "
                   "end {:+.4f} rad\n",
                   series.source, 100 * frames[reference].eps_a, sums.count[side], name, sums.start_e[side] / n,
                   sums.end_e[side] / n, sums.end_w[side] / n);
    }
    return evo_json;
}

/// bands.json: input, sizes, states and notes, then the results per state, the evolution, the breakage share.
void write_bands_json(const options& opt, const saved_run& run, double radius, const std::vector<std::string>& notes,
                      const mhbs::io::json_object& by_state, const mhbs::io::json_object& evolution,
                      const mhbs::io::json_object& breakage_share) {
    mhbs::io::json_object j;
    j.string("input", opt.in)
        .number("d50", run.d50)
        .number("circle_radius", radius)
        .number("circle_radius_d50", radius / run.d50);
    std::string names;
    for (const auto& s : run.states) names += s.name;
    j.string("states", names);
    for (std::size_t k = 0; k < notes.size(); ++k) j.string(fmt::format("note_{}", k + 1), notes[k]);
    j.object("results", by_state);
    j.object("evolution", evolution);
    j.object("breakage_since_B_in_band", breakage_share);
    j.save(opt.out + "/bands.json");
}

}  // namespace

int main(int argc, char** argv) {
    return mhbs_examples::run_main("localization", [&] {
        const auto opt = parse_options(argc, argv);
        if (!opt) return 0;  // --help printed the usage
        std::vector<std::string> notes;  // bands.json note_1, note_2, ... in this order
        const auto states = saved_states(opt->in, notes);
        fs::create_directories(opt->out);  // only once --in is known to hold state O
        const auto run = read_states(opt->in, states);
        add_method_notes(opt->in, run, notes);
        const double radius = opt->circle_radius.value_or(3 * run.d50);

        output_folder folder{opt->out, opt->png};
        const auto results = analyse_states(*opt, run, radius, folder);
        const auto breakage_share = breakage_since_b(run, results.band_since_o);
        const auto evolution = evolution_in_and_out(*opt, run, results.band_since_o, folder);
        write_bands_json(*opt, run, radius, notes, results.by_state, evolution, breakage_share);
        fmt::print("results in {}/ (bands.json, {} files of fields and pictures{})\n", opt->out, folder.files.size(),
                   opt->png && mhbs::io::png_converter_available() ? ", SVG + PNG" : ", SVG");
        return 0;
    });
}
