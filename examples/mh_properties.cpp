// mh_properties: hydrate bond properties and strength envelope at one state (T, sigma_w).
//
// A command-line front end to mhbs/hydrate: Eq. 12 (phase distance), Eq. 11 (E, sigma_c, sigma_t),
// Eq. 9, 10 (bond resistances and envelope). Prints a table, or one JSON object with --json;
// optionally writes the envelope as CSV and as an SVG plot. Argument parsing is deliberately local
// and small. Exit code 2 on bad or missing arguments.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "common/run_main.hpp"
#include "mhbs/hydrate/hydrate.hpp"

namespace {

constexpr double mu_b = 0.5;  // bond friction coefficient (spec section 4, Table 3)

constexpr std::string_view usage = R"(usage: mh_properties --temperature K --water-pressure Pa [options]

Hydrate (MH) bond properties at temperature T and water pressure sigma_w (mhbs spec section 5,
Eq. 11, 12) and the bond strength envelope (Eq. 9, 10).

required:
  --temperature K        temperature in kelvin, [200, 330]
  --water-pressure Pa    water pressure sigma_w in pascals, [0, 1e8] (0 to 100 MPa)
options:
  --phase paper|signed   phase-distance policy (default paper: |v| as printed in the source;
                         signed: L = -v, no hydrate beyond the equilibrium line)
  --density kg/m3        hydrate density, (0, 1200] (default 900; rho* = density / 1000)
  --lcr m                critical bond distance l_cr in metres, [6e-4, 1.5e-3] (default 6e-4)
  --width m              bond width B = beta_b r in metres, > 0 (default 3.8e-3)
  --json                 print one JSON object instead of the table
  --envelope FILE.csv    write the envelope: columns Fn_b (N), R_sb (N), R_rb (N m), from -R_tb to R_cb
  --plot FILE.svg        draw both envelopes as an SVG picture
  --help                 show this text
Forces are per metre of disc thickness (2D, unit thickness).
)";

using mhbs_examples::usage_error;

struct options {
    std::optional<double> temperature;
    std::optional<double> water_pressure;
    std::string phase = "paper";
    double density = 900.0;
    double l_cr = 6e-4;
    double width = 3.8e-3;
    bool json = false;
    std::string envelope_csv;
    std::string plot_svg;
    bool help = false;
};

double parse_number(std::string_view flag, std::string_view text) {
    double value = 0.0;
    const auto* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc{} || ptr != end || !std::isfinite(value))
        throw usage_error{fmt::format("{}: '{}' is not a number", flag, text)};
    return value;
}

options parse_arguments(int argc, char** argv) {
    options o;
    for (int i = 1; i < argc; ++i) {
        std::string_view arg = argv[i];
        std::optional<std::string_view> inline_value;  // --flag=value
        if (const auto eq = arg.find('='); arg.starts_with("--") && eq != std::string_view::npos) {
            inline_value = arg.substr(eq + 1);
            arg = arg.substr(0, eq);
        }
        const auto value = [&]() -> std::string_view {
            if (inline_value) return *inline_value;
            if (i + 1 >= argc) throw usage_error{fmt::format("{} needs a value", arg)};
            return argv[++i];
        };
        const auto no_value = [&] {
            if (inline_value) throw usage_error{fmt::format("{} takes no value", arg)};
        };
        if (arg == "--help" || arg == "-h") {
            no_value();
            o.help = true;
        } else if (arg == "--json") {
            no_value();
            o.json = true;
        } else if (arg == "--temperature") {
            o.temperature = parse_number(arg, value());
        } else if (arg == "--water-pressure") {
            o.water_pressure = parse_number(arg, value());
        } else if (arg == "--density") {
            o.density = parse_number(arg, value());
        } else if (arg == "--lcr") {
            o.l_cr = parse_number(arg, value());
        } else if (arg == "--width") {
            o.width = parse_number(arg, value());
        } else if (arg == "--phase") {
            o.phase = std::string(value());
            if (o.phase != "paper" && o.phase != "signed")
                throw usage_error{fmt::format("--phase: '{}' is not a policy (valid: paper, signed)", o.phase)};
        } else if (arg == "--envelope") {
            o.envelope_csv = std::string(value());
        } else if (arg == "--plot") {
            o.plot_svg = std::string(value());
        } else {
            throw usage_error{fmt::format("unknown argument '{}'", arg)};
        }
    }
    return o;
}

// Runs a library check and reports its failure under the command-line flag that fed it.
template <class Check>
void check_flag(std::string_view flag, Check&& check) {
    try {
        check();
    } catch (const mhbs::invalid_parameter& e) {
        throw usage_error{fmt::format("{}: {}", flag, e.what())};
    }
}

void validate(const options& o) {
    if (!o.temperature) throw usage_error{"--temperature is required (kelvin, [200, 330])"};
    if (!o.water_pressure)
        throw usage_error{"--water-pressure is required (pascals, [0, 1e8], i.e. 0 to 100 MPa)"};
    check_flag("--temperature", [&] { mhbs::check_temperature(*o.temperature); });
    check_flag("--water-pressure", [&] { mhbs::check_water_pressure(*o.water_pressure); });
    if (!(o.density > 0.0 && o.density <= 1200.0))
        throw usage_error{fmt::format("--density: {} is outside (0, 1200] kg/m3 (rho* = density / 1000 "
                                      "must lie in (0, 1.2]; the default is 900)",
                                      o.density)};
    if (o.density <= 1.2)
        fmt::print(stderr, "mh_properties: note: --density {} kg/m3 is rho* = {}; give kg/m3 "
                           "(e.g. 900), not g/cm3 or rho*\n", o.density, o.density / 1000.0);
    check_flag("--lcr", [&] { mhbs::check_lcr(o.l_cr); });
    check_flag("--width", [&] { mhbs::require_positive("bond width B (m)", o.width); });
}

struct result {
    mhbs::mh_properties props;
    mhbs::envelope_parameters shape;
    double R_tb, R_cb;
};

result compute(const options& o) {
    const double rho_star = o.density / 1000.0;
    result r{};
    r.props = o.phase == "signed"
                  ? mhbs::hydrate_properties<mhbs::signed_phase>(*o.temperature, *o.water_pressure, rho_star)
                  : mhbs::hydrate_properties<mhbs::paper_phase>(*o.temperature, *o.water_pressure, rho_star);
    r.shape = mhbs::envelope_parameters_from_lcr(o.l_cr);
    r.R_tb = mhbs::tensile_resistance(o.width, r.props.sigma_t);
    r.R_cb = mhbs::compressive_resistance(o.width, r.props.sigma_c);
    return r;
}

double shear_at(const result& r, double Fn) {
    return mhbs::bond_shear_resistance(Fn, r.R_tb, r.R_cb, mu_b, r.shape.g_s, r.shape.f_s);
}
double rolling_at(const result& r, const options& o, double Fn) {
    return mhbs::bond_rolling_resistance(Fn, r.R_tb, r.R_cb, o.width, r.shape.g_r, r.shape.f_r);
}

bool has_bond(const result& r) { return r.R_tb + r.R_cb > 0.0; }

void print_table(const options& o, const result& r) {
    const auto& m = r.props;
    fmt::print("mhbs hydrate bond at T = {} K, sigma_w = {} MPa ({} phase policy)\n\n", m.T,
               m.sigma_w / 1e6, m.policy);
    const auto row = [](std::string_view name, std::string_view value, std::string_view note = {}) {
        fmt::print("  {:<36} {:>16}  {}\n", name, value, note);
    };
    row("relative density rho*", fmt::format("{:g}", m.rho_star));
    row("region (Eq. 12)", mhbs::to_string(m.region));
    row("phase distance L (Eq. 12)", fmt::format("{:.6g}", m.L));
    row("equilibrium T at sigma_w", fmt::format("{:.2f}", m.T_eq), "K");
    row(m.margin_beyond_equilibrium_K > 0 ? "beyond equilibrium by" : "inside equilibrium by",
        fmt::format("{:.2f}", std::abs(m.margin_beyond_equilibrium_K)), "K");
    row("Young's modulus E (Eq. 11a)", fmt::format("{:.6g}", m.E / 1e6), "MPa");
    row("compressive strength sigma_c (11b)", fmt::format("{:.6g}", m.sigma_c / 1e6), "MPa");
    row("tensile strength sigma_t (11c)", fmt::format("{:.6g}", m.sigma_t / 1e6), "MPa");
    fmt::print("\n  bond: B = {:g} mm, l_cr = {:g} mm, mu_b = {:g}\n", o.width * 1e3, o.l_cr * 1e3, mu_b);
    row("tensile resistance R_tb (Eq. 9a)", fmt::format("{:.6g}", r.R_tb / 1e3), "kN");
    row("compressive resistance R_cb (9b)", fmt::format("{:.6g}", r.R_cb / 1e3), "kN");
    row("shear envelope f_s, g_s (Eq. 10)", fmt::format("{:.4f}, {:.4f}", r.shape.f_s, r.shape.g_s));
    row("rolling envelope f_r, g_r (Eq. 10)", fmt::format("{:.4f}, {:.4f}", r.shape.f_r, r.shape.g_r));
    row("R_sb at Fn_b = 0 (Eq. 9c)", fmt::format("{:.6g}", shear_at(r, 0.0) / 1e3), "kN");
    row("R_rb at Fn_b = 0 (Eq. 9d)", fmt::format("{:.6g}", rolling_at(r, o, 0.0)), "N m");
    if (m.beyond_equilibrium && m.L > 0.0)
        fmt::print("\n  note: the state lies beyond the fitted equilibrium line; the paper policy still\n"
                   "  reports a bond (use --phase signed for the physical behaviour).\n");
    if (!has_bond(r))
        fmt::print("\n  no hydrate bond at this state ({}).\n",
                   m.L <= 0.0 ? "L <= 0" : "Eq. 11 gives no strength at this density");
}

void print_json(const options& o, const result& r) {
    const auto& m = r.props;
    fmt::print("{{\"T\": {}, \"sigma_w\": {}, \"phase\": \"{}\", \"rho_star\": {}, \"region\": \"{}\", "
               "\"L\": {}, \"E\": {}, \"sigma_c\": {}, \"sigma_t\": {}, \"T_eq\": {}, "
               "\"margin_beyond_equilibrium_K\": {}, \"beyond_equilibrium\": {}, "
               "\"l_cr\": {}, \"B\": {}, \"mu_b\": {}, \"R_tb\": {}, \"R_cb\": {}, "
               "\"f_s\": {}, \"g_s\": {}, \"f_r\": {}, \"g_r\": {}}}\n",
               m.T, m.sigma_w, m.policy, m.rho_star, mhbs::to_string(m.region), m.L, m.E, m.sigma_c,
               m.sigma_t, m.T_eq, m.margin_beyond_equilibrium_K, m.beyond_equilibrium, o.l_cr, o.width,
               mu_b, r.R_tb, r.R_cb, r.shape.f_s, r.shape.g_s, r.shape.f_r, r.shape.g_r);
}

struct file {
    std::FILE* f;
    explicit file(const std::string& path) : f(std::fopen(path.c_str(), "w")) {}
    ~file() {
        if (f) std::fclose(f);
    }
    file(const file&) = delete;
    file& operator=(const file&) = delete;
};

// Normal forces from -R_tb to R_cb inclusive; a single point at 0 when there is no bond.
std::vector<double> normal_forces(const result& r, int n) {
    if (!has_bond(r)) return {0.0};
    std::vector<double> Fn(n + 1);
    for (int i = 0; i <= n; ++i) Fn[i] = i == n ? r.R_cb : -r.R_tb + (r.R_tb + r.R_cb) * (double(i) / n);
    return Fn;
}

bool write_envelope_csv(const options& o, const result& r) {
    file out(o.envelope_csv);
    if (!out.f) return false;
    fmt::print(out.f, "Fn_b,R_sb,R_rb\n");
    for (const double Fn : normal_forces(r, 200))
        fmt::print(out.f, "{:.10g},{:.10g},{:.10g}\n", Fn, shear_at(r, Fn), rolling_at(r, o, Fn));
    return std::ferror(out.f) == 0;
}

// ---- SVG plot: both envelopes over Fn_b, R_sb on the left axis, R_rb on the right ----

struct ticks {
    double step;
    std::vector<double> values;
};

// 1-2-5 ticks covering [lo, hi] with about `target` intervals.
ticks nice_ticks(double lo, double hi, int target) {
    const double raw = (hi - lo) / target;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / mag;
    const double step = (f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0) * mag;
    ticks t{step, {}};
    for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1.0)
        t.values.push_back(k * step + 0.0);  // + 0.0 turns -0 into 0
    return t;
}

std::string label(double v) { return fmt::format("{:g}", std::abs(v) < 1e-12 ? 0.0 : v); }

bool write_plot_svg(const options& o, const result& r) {
    file out(o.plot_svg);
    if (!out.f) return false;
    constexpr double W = 860, H = 540, left = 90, right = 90, top = 78, bottom = 78;
    constexpr double pw = W - left - right, ph = H - top - bottom;
    const char* blue = "#1f5fa8";
    const char* orange = "#d0631b";
    const auto& m = r.props;
    const bool bond = has_bond(r);

    // Data: kN for forces, N m for moments. A degenerate (no-bond) plot still gets unit axes.
    const auto Fn = normal_forces(r, 400);
    double x_lo = bond ? -r.R_tb / 1e3 : -1.0, x_hi = bond ? r.R_cb / 1e3 : 1.0;
    if (x_hi - x_lo <= 0.0) x_hi = x_lo + 1.0;
    double ys_max = 0.0, yr_max = 0.0;
    for (const double F : Fn) {
        ys_max = std::max(ys_max, shear_at(r, F) / 1e3);
        yr_max = std::max(yr_max, rolling_at(r, o, F));
    }
    const ticks xt = nice_ticks(x_lo, x_hi, 8);
    const ticks yst = nice_ticks(0.0, ys_max > 0 ? ys_max * 1.15 : 1.0, 6);
    const ticks yrt = nice_ticks(0.0, yr_max > 0 ? yr_max * 1.15 : 1.0, 6);
    const double ys_top = yst.values.back() < ys_max * 1.15 ? yst.values.back() + yst.step : yst.values.back();
    const double yr_top = yrt.values.back() < yr_max * 1.15 ? yrt.values.back() + yrt.step : yrt.values.back();
    const auto px = [&](double x) { return left + (x - x_lo) / (x_hi - x_lo) * pw; };
    const auto py_s = [&](double y) { return top + ph - y / ys_top * ph; };
    const auto py_r = [&](double y) { return top + ph - y / yr_top * ph; };

    fmt::print(out.f,
               "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
               "font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"13\">\n"
               "<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n",
               W, H);
    fmt::print(out.f,
               "<text x=\"{}\" y=\"28\" text-anchor=\"middle\" font-size=\"16\" font-weight=\"bold\">"
               "MH bond strength envelope (Eq. 9c, 9d)</text>\n"
               "<text x=\"{}\" y=\"50\" text-anchor=\"middle\" fill=\"#444\">T = {} K, sigma_w = {} MPa, "
               "{} policy, L = {:.4g}; B = {:g} mm, l_cr = {:g} mm, mu_b = {:g}</text>\n",
               W / 2, W / 2, m.T, m.sigma_w / 1e6, m.policy, m.L, o.width * 1e3, o.l_cr * 1e3, mu_b);

    // Grid and ticks.
    for (const double x : xt.values) {
        const double X = px(x);
        fmt::print(out.f,
                   "<line x1=\"{0:.2f}\" y1=\"{1}\" x2=\"{0:.2f}\" y2=\"{2}\" stroke=\"#e4e4e4\"/>\n"
                   "<line x1=\"{0:.2f}\" y1=\"{2}\" x2=\"{0:.2f}\" y2=\"{3}\" stroke=\"black\"/>\n"
                   "<text x=\"{0:.2f}\" y=\"{4}\" text-anchor=\"middle\">{5}</text>\n",
                   X, top, top + ph, top + ph + 6, top + ph + 21, label(x));
    }
    for (const double y : yst.values) {
        if (y > ys_top) continue;
        const double Y = py_s(y);
        fmt::print(out.f,
                   "<line x1=\"{0}\" y1=\"{1:.2f}\" x2=\"{2}\" y2=\"{1:.2f}\" stroke=\"#e4e4e4\"/>\n"
                   "<line x1=\"{3}\" y1=\"{1:.2f}\" x2=\"{0}\" y2=\"{1:.2f}\" stroke=\"{5}\"/>\n"
                   "<text x=\"{4}\" y=\"{6:.2f}\" text-anchor=\"end\" fill=\"{5}\">{7}</text>\n",
                   left, Y, left + pw, left - 6, left - 9, blue, Y + 4.5, label(y));
    }
    for (const double y : yrt.values) {
        if (y > yr_top) continue;
        const double Y = py_r(y);
        fmt::print(out.f,
                   "<line x1=\"{0}\" y1=\"{1:.2f}\" x2=\"{2}\" y2=\"{1:.2f}\" stroke=\"{4}\"/>\n"
                   "<text x=\"{3}\" y=\"{5:.2f}\" fill=\"{4}\">{6}</text>\n",
                   left + pw, Y, left + pw + 6, left + pw + 9, orange, Y + 4.5, label(y));
    }
    // Fn_b = 0 separates tension from compression.
    if (x_lo < 0.0 && x_hi > 0.0) {
        const double X0 = px(0.0);
        fmt::print(out.f,
                   "<line x1=\"{0:.2f}\" y1=\"{1}\" x2=\"{0:.2f}\" y2=\"{2}\" stroke=\"#888\" stroke-dasharray=\"5,4\"/>\n"
                   "<text x=\"{3:.2f}\" y=\"{4}\" text-anchor=\"end\" fill=\"#666\" font-style=\"italic\">tension</text>\n"
                   "<text x=\"{5:.2f}\" y=\"{4}\" fill=\"#666\" font-style=\"italic\">compression</text>\n",
                   X0, top, top + ph, X0 - 6, top + ph - 8, X0 + 6);
    }
    // Frame and axis titles.
    fmt::print(out.f,
               "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n"
               "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">bond normal force Fn_b (kN per m thickness; "
               "compression positive)</text>\n"
               "<text transform=\"translate({},{}) rotate(-90)\" text-anchor=\"middle\" fill=\"{}\">"
               "shear resistance R_sb (kN)</text>\n"
               "<text transform=\"translate({},{}) rotate(90)\" text-anchor=\"middle\" fill=\"{}\">"
               "rotational resistance R_rb (N m)</text>\n",
               left, top, pw, ph, left + pw / 2, H - 28, 30, top + ph / 2, blue, W - 30, top + ph / 2,
               orange);

    if (bond) {
        const auto polyline = [&](const char* colour, const char* dash, auto&& point) {
            fmt::print(out.f, "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"2.2\"{} points=\"", colour, dash);
            for (const double F : Fn) {
                const auto [X, Y] = point(F);
                fmt::print(out.f, "{:.2f},{:.2f} ", X, Y);
            }
            fmt::print(out.f, "\"/>\n");
        };
        polyline(blue, "", [&](double F) { return std::pair{px(F / 1e3), py_s(shear_at(r, F) / 1e3)}; });
        polyline(orange, " stroke-dasharray=\"8,4\"",
                 [&](double F) { return std::pair{px(F / 1e3), py_r(rolling_at(r, o, F))}; });
    } else {
        fmt::print(out.f,
                   "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"15\" fill=\"#a00\">"
                   "no hydrate bond at this state: R_tb = R_cb = 0</text>\n",
                   left + pw / 2, top + ph / 2);
    }

    // Legend, top left inside the frame where both envelopes are still low.
    const double lx = left + 14, ly = top + 12;
    fmt::print(out.f,
               "<rect x=\"{0}\" y=\"{1}\" width=\"262\" height=\"50\" fill=\"white\" fill-opacity=\"0.9\" stroke=\"#999\"/>\n"
               "<line x1=\"{2}\" y1=\"{3}\" x2=\"{4}\" y2=\"{3}\" stroke=\"{6}\" stroke-width=\"2.2\"/>\n"
               "<text x=\"{5}\" y=\"{7}\">R_sb, shear (left axis, kN)</text>\n"
               "<line x1=\"{2}\" y1=\"{8}\" x2=\"{4}\" y2=\"{8}\" stroke=\"{9}\" stroke-width=\"2.2\" stroke-dasharray=\"8,4\"/>\n"
               "<text x=\"{5}\" y=\"{10}\">R_rb, rotation (right axis, N m)</text>\n",
               lx, ly, lx + 10, ly + 16, lx + 42, lx + 50, blue, ly + 20.5, ly + 36, orange, ly + 40.5);
    fmt::print(out.f, "</svg>\n");
    return std::ferror(out.f) == 0;
}

}  // namespace

int main(int argc, char** argv) {
    return mhbs_examples::run_main("mh_properties", [&] {
        const options o = parse_arguments(argc, argv);
        if (o.help) {
            fmt::print("{}", usage);
            return 0;
        }
        validate(o);
        const result r = compute(o);  // inputs that pass the flag checks but not the model's: exit 2
        if (o.json)
            print_json(o, r);
        else
            print_table(o, r);

        int status = 0;
        if (!o.envelope_csv.empty() && !write_envelope_csv(o, r)) {
            fmt::print(stderr, "mh_properties: cannot write --envelope file '{}'\n", o.envelope_csv);
            status = 1;
        }
        if (!o.plot_svg.empty() && !write_plot_svg(o, r)) {
            fmt::print(stderr, "mh_properties: cannot write --plot file '{}'\n", o.plot_svg);
            status = 1;
        }
        return status;
    }, "run 'mh_properties --help' for usage");
}
