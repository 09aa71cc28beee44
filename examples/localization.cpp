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
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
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

/// Saved states in the order they were reached (summary.json), O first.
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
    for (const auto& b : bands) {
        const double dx = b.end_x - b.start_x, dy = b.end_y - b.start_y, L = std::hypot(dx, dy);
        if (!(L > 0)) continue;
        const double nx = -dy / L * 0.5 * b.thickness, ny = dx / L * 0.5 * b.thickness;
        for (double s : {-1.0, 0.0, 1.0})
            v.polylines.push_back({{b.start_x + s * nx, b.start_y + s * ny}, {b.end_x + s * nx, b.end_y + s * ny}});
    }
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

}  // namespace

int main(int argc, char** argv) {
    arguments args = make_arguments();
    std::string in, out, only;
    std::optional<std::pair<int, int>> grid_size;
    std::vector<user_circle> user_circles;
    int per_band = 3;
    double evolution_radius = 0;
    try {
        args.parse(argc, argv);
        if (args.help()) {
            fmt::print("{}", args.usage());
            return 0;
        }
        if (!args.has("in")) throw usage_error("--in DIR is required (a finished biaxial result folder)");
        in = args.text("in", "");
        out = args.text("out", in + "/localization");
        if (args.has("grid")) grid_size = parse_grid(args.text("grid", ""));
        only = args.text("states", "ABCDE");
        if (args.has("circle-radius") && !(args.number("circle-radius", 0) > 0))
            throw usage_error("--circle-radius must be positive (m)");
        if (args.has("circle")) user_circles = parse_circles(args.text("circle", ""));
        const auto n = args.integer("evolution-circles", 3);
        mhbs::require_in_closed("--evolution-circles", double(n), 1, 50);
        per_band = int(n);
        evolution_radius = args.number("evolution-radius", 0.0);
        if (args.has("evolution-radius")) mhbs::require_positive("--evolution-radius", evolution_radius);
    } catch (const usage_error& e) {
        fmt::print(stderr, "localization: {}\n", e.what());
        return 2;
    } catch (const mhbs::invalid_parameter& e) {
        fmt::print(stderr, "localization: {}\n", e.what());
        return 2;
    }
    const bool png = !args.has("no-png");

    try {
        std::vector<std::string> notes;
        const auto states = saved_states(in, notes);
        if (states.empty() || states.front().name != 'O')
            throw mhbs::invalid_parameter("--in", fmt::format("'{}' has no particles_O.csv (state O, start of shear)", in));
        fs::create_directories(out);

        std::map<char, m::disc_state> disc;
        std::map<char, std::vector<m::broken_bond>> bonds;
        std::map<char, bool> bonds_ok;
        for (const auto& s : states) {
            disc[s.name] = m::read_disc_state(in, s.name);
            bool ok = false;
            bonds[s.name] = m::read_broken_bonds(in, s.name, &ok);
            bonds_ok[s.name] = ok;
        }
        const auto& O = disc.at('O');
        const double d50 = m::median_diameter(O);
        const double radius = args.number("circle-radius", 3 * d50);
        if (!bonds_ok['O'])
            notes.push_back("no broken_bonds_<S>.csv in the folder: the bond breakage criterion is skipped");
        const bool all_with_shear = std::all_of(states.begin(), states.end(), [&](const auto& s) {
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

        // Mosaic blocks about 4 D50, assigned at O.
        const auto outline_O = m::outline_of(O, d50);
        const double block = 4 * d50;
        const auto mosaic = mhbs::io::mosaic_colours(
            O.x, O.y, outline_O.x0(), outline_O.bottom, outline_O.x1(), outline_O.top,
            std::max(2, int(std::lround((outline_O.x1() - outline_O.x0()) / block))),
            std::max(2, int(std::lround((outline_O.top - outline_O.bottom) / block))));

        m::band_options bo;
        bo.d50 = d50;
        bo.max_bands = 2;

        auto to_png = [&](const std::string& svg) {
            if (png) mhbs::io::svg_to_png(svg, svg.substr(0, svg.size() - 4) + ".png");
        };

        mhbs::io::json_object by_state;
        std::vector<std::string> files;
        std::map<char, std::vector<m::band>> band_since_o;  // per state: deformation bands (APR if none)
        fmt::print("{:<6} {:<8} {:<14} {:>6}  {}\n", "state", "since", "criterion", "type", "bands (inclination deg, thickness D50)");
        for (std::size_t si = 1; si < states.size(); ++si) {
            const char S = states[si].name;
            if (only.find(S) == std::string::npos) continue;
            const auto& now = disc.at(S);
            const auto outline = m::outline_of(now, d50);
            const auto grid = m::localization_grid(outline, grid_size ? grid_size->first : 0,
                                                   grid_size ? grid_size->second : 0, d50, radius);
            const auto pairs = m::geometric_contacts(now);
            bool forces_ok = false, forces_with_shear = false;
            const auto forces = m::read_contact_forces(in, S, &forces_ok, &forces_with_shear);

            std::vector<char> refs{'O'};
            if (states[si - 1].name != 'O') refs.push_back(states[si - 1].name);
            mhbs::io::json_object state_json;
            state_json.number("eps_a", states[si].eps_a)
                .numbers("grid", {double(grid.nx), double(grid.ny)})
                .number("spacing_m", grid.spacing)
                .integer("geometric_contacts", (long long)pairs.size());
            for (char R : refs) {
                const auto& ref = disc.at(R);
                m::localization_sources src;
                const bool have_bonds = bonds_ok[R] && bonds_ok[S];
                auto f = m::localization_fields(grid, ref, now, outline, pairs, have_bonds ? &bonds.at(R) : nullptr,
                                                have_bonds ? &bonds.at(S) : nullptr, forces_ok ? &forces : nullptr, src);
                const std::string tag = fmt::format("{}_since_{}", S, R);
                m::write_fields_csv(f, fmt::format("{}/fields_{}.csv", out, tag));
                files.push_back(fmt::format("fields_{}.csv", tag));

                mhbs::io::json_object rj;
                std::vector<std::pair<std::string, m::band_analysis>> found;
                std::map<m::band_criterion, m::band_analysis> per;
                std::map<m::band_criterion, m::scalar_field> fields;
                for (auto c : m::band_criteria) {
                    mhbs::io::json_object cj;
                    const auto field = m::criterion_field(f, c, src);
                    if (!field) {
                        cj.boolean("available", false);
                        if (c == m::band_criterion::stress)
                            cj.string("note", forces_ok ? "contacts file has no force-carrying contacts at this state"
                                                        : "no contacts_<S>.csv (no forces saved)");
                        else if (c == m::band_criterion::bond_breakage)
                            cj.string("note", have_bonds ? "no bond broke in this interval" : "no broken_bonds_<S>.csv");
                        rj.object(m::criterion_name(c), cj);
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
                            .string("note", forces_with_shear ? "normal and shear forces" : "normal forces only");
                    std::string line;
                    for (std::size_t b = 0; b < an.bands.size(); ++b) {
                        cj.object(fmt::format("band_{}", b + 1), band_json(an.bands[b]));
                        line += fmt::format("  {:5.1f} deg {:5.2f} D50{}", an.bands[b].inclination_deg,
                                            an.bands[b].thickness_d50,
                                            an.bands[b].reaches_bottom || an.bands[b].reaches_top ? " (platen)" : "");
                    }
                    fmt::print("{:<6} {:<8} {:<14} {:>6}  {}\n", S, R, m::criterion_name(c), an.type,
                               line.empty() ? "no band" : line);
                    rj.object(m::criterion_name(c), cj);
                    found.emplace_back(m::criterion_name(c), an);
                    per[c] = std::move(an);
                    fields[c] = *field;
                }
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
                rj.object("average", aj);
                fmt::print("{:<6} {:<8} {:<14} {:>6} {}\n", S, R, "average", avg.type, line.empty() ? "  no band" : line);
                state_json.object(fmt::format("since_{}", R), rj);
                if (R == 'O') {
                    for (auto c : {m::band_criterion::deformation, m::band_criterion::apr})
                        if (per.count(c) && !per[c].bands.empty()) {
                            band_since_o[S] = per[c].bands;
                            break;
                        }
                }
                // Every field across each deformation band: how the band differs from its sides.
                if (per.count(m::band_criterion::deformation)) {
                    const auto& bands = per[m::band_criterion::deformation].bands;
                    for (std::size_t b = 0; b < bands.size(); ++b) {
                        const auto profile = m::band_profile(f, &fields.at(m::band_criterion::deformation), bands[b], d50,
                                                             20 * d50);
                        const std::string name = fmt::format("profile_{}_band{}.csv", tag, b + 1);
                        m::write_band_profile_csv(profile, d50, fmt::format("{}/{}", out, name));
                        files.push_back(name);
                    }
                }

                // Pictures.
                const m::disc_layer discs{now.x, now.y, now.r};
                auto bands_of = [&](m::band_criterion c) {
                    auto it = per.find(c);
                    return it == per.end() ? std::vector<m::band>{} : it->second.bands;
                };
                // Writes <tag>_<kind>.svg with `write(path)`, its PNG, and lists it.
                auto save = [&](const std::string& kind, const auto& write) {
                    const std::string svg = fmt::format("{}/{}_{}.svg", out, tag, kind);
                    write(svg);
                    to_png(svg);
                    files.push_back(fmt::format("{}_{}.svg", tag, kind));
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
                const std::string when = fmt::format("state {} ({:.2f} %) since {}", S, 100 * states[si].eps_a, R);
                map(fields.at(m::band_criterion::deformation), "shear_strain", "Shear strain, " + when, "gamma",
                    m::colour_scale::sequential, bands_of(m::band_criterion::deformation));
                map(f.field(f.apr), "apr", "Pure rotation (APR over the interval), " + when, "rad",
                    m::colour_scale::diverging, bands_of(m::band_criterion::apr));
                {
                    // Particle velocity as displacement over the interval (spec section 9), one arrow
                    // per circle of a coarser grid (cells of 4 D50) so the arrows can be read.
                    const auto coarse = m::localization_grid(outline, 0, 0, 4 * d50, 2 * d50);
                    m::localization_sources unused;
                    const auto cf = m::localization_fields(coarse, ref, now, outline, pairs, nullptr, nullptr, nullptr, unused);
                    m::field_picture p;
                    p.title = "Displacement (mean per circle), " + when;
                    p.unit = "m over the interval";
                    p.discs = discs;
                    p.bands = bands_of(m::band_criterion::deformation);
                    save("velocity", [&](const std::string& svg) { m::write_velocity_arrows_svg(cf, p, svg); });
                }
                if (R == 'O') {
                    map(f.field(f.void_ratio), "void_ratio", fmt::format("Void ratio, state {} ({:.2f} %)", S, 100 * states[si].eps_a),
                        "e", m::colour_scale::sequential, bands_of(m::band_criterion::deformation));
                    if (per.count(m::band_criterion::bond_breakage))
                        map(f.field(f.breakage_density), "bond_breakage", "Bond breakage density, " + when, "1/m^2",
                            m::colour_scale::sequential, bands_of(m::band_criterion::bond_breakage));
                    if (per.count(m::band_criterion::stress)) {
                        m::field_picture p;
                        p.title = fmt::format("Principal stresses ({}), state {} ({:.2f} %)",
                                              forces_with_shear ? "contact forces" : "normal forces only", S,
                                              100 * states[si].eps_a);
                        p.discs = discs;
                        p.bands = bands_of(m::band_criterion::stress);
                        save("stress_crosses", [&](const std::string& svg) { m::write_stress_crosses_svg(f, p, svg); });
                    }
                    // Deformation pattern: mosaic assigned at O, drawn at S, with the deformation bands.
                    mhbs::io::specimen_view v;
                    v.x = now.x;
                    v.y = now.y;
                    v.r = now.r;
                    v.colour_index = mosaic;
                    add_band_lines(v, bands_of(m::band_criterion::deformation));
                    v.title = fmt::format("Deformation pattern, state {} ({:.2f} %), deformation bands", S,
                                          100 * states[si].eps_a);
                    save("mosaic", [&](const std::string& svg) { mhbs::io::write_specimen_svg(v, svg); });
                }
            }
            by_state.object(std::string(1, S), state_json);
        }

        // Spec section 10: the breakage after the peak concentrates in the band. Share of the bonds
        // broken since B that lie inside the bands of each later state (deformation, APR if none).
        mhbs::io::json_object share_json;
        if (std::any_of(states.begin(), states.end(), [](const auto& st) { return st.name == 'B'; })) {
            bool have_b = false;
            const auto at_b = m::read_broken_bonds(in, 'B', &have_b);
            for (const auto& st : states) {
                if (st.name == 'O' || st.name == 'A' || st.name == 'B' || !band_since_o.count(st.name) || !have_b) continue;
                bool have_s = false;
                const auto at_s = m::read_broken_bonds(in, st.name, &have_s);
                if (!have_s || at_s.size() < at_b.size()) continue;
                const auto share = m::breakage_inside_bands(at_s, at_b.size(), band_since_o.at(st.name));
                fmt::print("bonds broken from B to {}: {} of {} inside the band(s) of {} ({:.1f} %)\n", st.name, share.inside,
                           share.total, st.name, 100 * share.fraction());
                mhbs::io::json_object sj;
                sj.integer("broken_since_B", (long long)share.total)
                    .integer("inside", (long long)share.inside)
                    .number("fraction_inside", share.fraction());
                share_json.object(std::string(1, st.name), sj);
            }
        }

        // Evolution inside and outside the band.
        mhbs::io::json_object evo_json;
        {
            char ref_state = 0;
            for (std::size_t si = 1; si < states.size(); ++si)
                if (only.find(states[si].name) != std::string::npos) ref_state = states[si].name;  // the last (E if saved)
            auto frames = m::read_frame_series(in);
            std::string source = fmt::format("frames/ ({} frames)", frames.size());
            if (frames.size() < 2) {
                frames.clear();
                for (const auto& s : states) frames.push_back({s.eps_a, disc.at(s.name)});
                source = fmt::format("named states ({} frames; run biaxial with --frame-strain for a finer series)",
                                     frames.size());
            }
            double ref_eps = frames.back().eps_a;
            for (const auto& s : states)
                if (s.name == ref_state) ref_eps = s.eps_a;
            std::size_t reference = 0;
            for (std::size_t f = 1; f < frames.size(); ++f)
                if (std::abs(frames[f].eps_a - ref_eps) < std::abs(frames[reference].eps_a - ref_eps)) reference = f;
            const std::vector<m::band> bands = ref_state && band_since_o.count(ref_state) ? band_since_o.at(ref_state)
                                                                                        : std::vector<m::band>{};
            std::vector<m::evolution_circle> circles;
            if (!user_circles.empty()) {
                for (const auto& u : user_circles)
                    circles.push_back({u.circle, u.side >= 0 ? u.side == 1 : m::inside_bands(bands, u.circle.x, u.circle.y)});
            } else {
                m::circle_placement cp;
                cp.per_band = per_band;
                cp.radius = evolution_radius;
                cp.d50 = d50;
                circles = m::place_circles(bands, m::outline_of(frames[reference].discs, d50), cp);
            }
            evo_json.string("frames", source)
                .string("reference_state", ref_state ? std::string(1, ref_state) : "")
                .number("reference_eps_a", frames[reference].eps_a)
                .string("circles_from", user_circles.empty() ? "band at the reference state" : "--circle")
                .boolean("follow_material", !args.has("fixed-circles"))
                .integer("circles", (long long)circles.size());
            if (circles.empty()) {
                evo_json.string("note", bands.empty() ? "no band found at the reference state: no circles placed (give --circle)"
                                                      : "no circle fits inside the specimen");
                fmt::print("evolution: no circles ({})\n", bands.empty() ? "no band at the reference state" : "none fits");
            } else {
                m::band_evolution_options eo;
                eo.follow_material = !args.has("fixed-circles");
                const auto rows = m::band_evolution(frames, reference, circles, eo);
                m::write_band_evolution_csv(rows, out + "/band_evolution.csv");
                files.push_back("band_evolution.csv");

                mhbs::io::chart ce, co;
                ce.title = fmt::format("Void ratio in circles inside (red) and outside (blue) the band, placed at {:.2f} %",
                                       100 * frames[reference].eps_a);
                ce.x_label = co.x_label = "axial strain eps_a (%)";
                ce.y_label = "planar void ratio e";
                co.title = "Pure rotation value Omega (Eq. 15) in the same circles";
                co.y_label = "Omega (rad)";
                bool named_in = false, named_out = false;
                double end_e[2] = {0, 0}, end_w[2] = {0, 0}, start_e[2] = {0, 0};
                int count[2] = {0, 0};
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
                    ++count[side];
                    start_e[side] += se.y.front();
                    end_e[side] += se.y.back();
                    end_w[side] += so.y.back();
                }
                const std::string svg = out + "/band_evolution.svg";
                write_two_panels(ce, co, svg);
                to_png(svg);
                files.push_back("band_evolution.svg");
                for (int side = 1; side >= 0; --side) {
                    if (!count[side]) continue;
                    const double n = count[side];
                    const char* name = side ? "inside" : "outside";
                    mhbs::io::json_object sj;
                    sj.integer("circles", count[side])
                        .number("void_ratio_start", start_e[side] / n)
                        .number("void_ratio_end", end_e[side] / n)
                        .number("omega_end", end_w[side] / n);
                    evo_json.object(name, sj);
                    fmt::print("evolution ({}, reference {:.2f} %): {} circles {}: void ratio {:.4f} -> {:.4f}, Omega at the "
                               "end {:+.4f} rad\n",
                               source, 100 * frames[reference].eps_a, count[side], name, start_e[side] / n,
                               end_e[side] / n, end_w[side] / n);
                }
            }
        }

        mhbs::io::json_object j;
        j.string("input", in)
            .number("d50", d50)
            .number("circle_radius", radius)
            .number("circle_radius_d50", radius / d50);
        std::string names;
        for (const auto& s : states) names += s.name;
        j.string("states", names);
        for (std::size_t k = 0; k < notes.size(); ++k) j.string(fmt::format("note_{}", k + 1), notes[k]);
        j.object("results", by_state);
        j.object("evolution", evo_json);
        j.object("breakage_since_B_in_band", share_json);
        j.save(out + "/bands.json");
        fmt::print("results in {}/ (bands.json, {} files of fields and pictures{})\n", out, files.size(),
                   png && mhbs::io::png_converter_available() ? ", SVG + PNG" : ", SVG");
    } catch (const mhbs::invalid_parameter& e) {
        fmt::print(stderr, "localization: {}\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        fmt::print(stderr, "localization: {}\n", e.what());
        return 1;
    }
    return 0;
}
