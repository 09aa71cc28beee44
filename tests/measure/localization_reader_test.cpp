// Reading a biaxial result folder (result_folder.hpp) and the localization fields built from saved
// states (localization.hpp): JSON lookup, CSV files, geometric contacts, the specimen outline, and
// fields of known motions (rigid translation, uniform spin).
#include <unistd.h>  // getpid: one scratch folder per test process (ctest runs them side by side)

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

#include "mhbs/io/json_object.hpp"
#include "mhbs/measure/localization.hpp"
#include "mhbs/measure/result_folder.hpp"

namespace m = mhbs::measure;

namespace {

/// A square lattice of touching discs of radius r, n x 2n, lower-left disc at (r, r).
m::disc_state lattice(int n, double r) {
    m::disc_state s;
    for (int b = 0; b < 2 * n; ++b)
        for (int a = 0; a < n; ++a) {
            s.x.push_back(r + 2 * r * a);
            s.y.push_back(r + 2 * r * b);
            s.r.push_back(r);
            s.rotation.push_back(0);
        }
    return s;
}

std::string temp_dir(const std::string& name) {
    const auto d = std::filesystem::temp_directory_path() / ("mhbs_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d.string();
}

}  // namespace

TEST_CASE("json lookup reads numbers, nested keys, null and strings", "[measure][localization]") {
    mhbs::io::json_object inputs;
    inputs.number("confining", 2e6).number("temperature", 274).string("phase", "paper");
    mhbs::io::json_object j;
    j.number("peak_q", 6588569.2362876274).number("residual_q", 2.2e6).number("nan_value", NAN)
        .string("states", "OBAC").numbers("states_eps_a", {0, 0.0008, 0.002, 0.02}).object("inputs", inputs)
        .number("confining", -1);  // a top-level key of the same name must not be taken for inputs.confining
    const std::string t = j.text();
    CHECK(m::json_number(t, "peak_q").value() == 6588569.2362876274);
    CHECK(m::json_number(t, "inputs.confining").value() == 2e6);
    CHECK(m::json_number(t, "confining").value() == -1);
    CHECK(std::isnan(m::json_number(t, "nan_value").value()));
    CHECK_FALSE(m::json_number(t, "missing"));
    CHECK_FALSE(m::json_number(t, "inputs.missing"));
    CHECK_FALSE(m::json_number(t, "states"));  // a string, not a number
    CHECK(m::json_string(t, "states").value() == "OBAC");
    CHECK(m::json_string(t, "inputs.phase").value() == "paper");
    CHECK(m::json_numbers(t, "states_eps_a") == std::vector<double>{0, 0.0008, 0.002, 0.02});
    const auto s = m::parse_biaxial_summary(t);
    CHECK(s.peak_q == 6588569.2362876274);
    CHECK(s.residual_q == 2.2e6);
    CHECK(s.confining == 2e6);
    CHECK(s.states == "OBAC");
    mhbs::io::json_object bad;
    bad.number("peak_q", 1);
    CHECK_THROWS_AS(m::parse_biaxial_summary(bad.text(), "x/summary.json"), mhbs::invalid_parameter);
}

TEST_CASE("state files round-trip; a malformed file is an error naming it", "[measure][localization]") {
    const std::string dir = temp_dir("reader");
    {
        std::ofstream f(dir + "/particles_O.csv");
        f << "x,y,r,rotation\n0.5,0.25,0.125,-1e-3\n1,2,0.5,3\n";
        std::ofstream b(dir + "/broken_bonds_O.csv");
        b << "x,y,mode\n0.1,0.2,3\n";
        std::ofstream c(dir + "/contacts_O.csv");
        c << "x_i,y_i,x_j,y_j,fn\n0.5,0.25,1,2,-7.5\n";
        std::ofstream cs(dir + "/contacts_B.csv");
        cs << "x_i,y_i,x_j,y_j,fn,fs\n0.5,0.25,1,2,-7.5,2.25\n";
        std::ofstream ci(dir + "/contacts_C.csv");  // as biaxial writes it now: disc indices last
        ci << "x_i,y_i,x_j,y_j,fn,fs,i,j\n0.5,0.25,1,2,-7.5,2.25,0,1\n";
        std::ofstream cbad(dir + "/contacts_D.csv");
        cbad << "x_i,y_i,x_j,y_j,fn,fs,i,j\n0.5,0.25,1,2,-7.5,2.25,0,-1\n";
        std::ofstream bad(dir + "/particles_A.csv");
        bad << "x,y,r,rotation\n1,2,3\n";
    }
    CHECK(m::has_state(dir, 'O'));
    CHECK_FALSE(m::has_state(dir, 'E'));
    const auto s = m::read_disc_state(dir, 'O');
    REQUIRE(s.size() == 2);
    CHECK(s.rotation[0] == -1e-3);
    CHECK(s.r[1] == 0.5);
    bool ok = false;
    const auto b = m::read_broken_bonds(dir, 'O', &ok);
    CHECK(ok);
    REQUIRE(b.size() == 1);
    CHECK(b[0].mode == 3);
    const auto none = m::read_broken_bonds(dir, 'E', &ok);
    CHECK_FALSE(ok);
    CHECK(none.empty());
    bool shear = true;
    const auto c = m::read_contact_forces(dir, 'O', &ok, &shear);
    REQUIRE(c.size() == 1);
    CHECK(c[0].fn == -7.5);
    CHECK(c[0].fs == 0);  // a folder from before the shear force was saved
    CHECK_FALSE(shear);
    const auto cs = m::read_contact_forces(dir, 'B', &ok, &shear);
    REQUIRE(cs.size() == 1);
    CHECK(shear);
    CHECK(cs[0].fn == -7.5);
    CHECK(cs[0].fs == 2.25);
    CHECK(m::contact_forces_have_shear(dir, 'B'));
    CHECK_FALSE(m::contact_forces_have_shear(dir, 'O'));
    CHECK_FALSE(m::contact_forces_have_shear(dir, 'E'));  // no file
    CHECK_THROWS_AS(m::read_disc_state(dir, 'A'), mhbs::invalid_parameter);
    CHECK_FALSE(cs[0].has_index);  // older folders: the discs are matched by their centres
    const auto ci = m::read_contact_forces(dir, 'C', &ok, &shear);
    REQUIRE(ci.size() == 1);
    CHECK(ci[0].has_index);
    CHECK(ci[0].i == 0);
    CHECK(ci[0].j == 1);
    CHECK(ci[0].fs == 2.25);
    CHECK_THROWS_WITH(m::read_contact_forces(dir, 'D'), Catch::Contains("disc index") && Catch::Contains("-1"));
}

TEST_CASE("geometric contacts agree with the all-pairs search", "[measure][localization]") {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0, 0.2), ur(0.003, 0.0045);
    m::disc_state s;
    for (int k = 0; k < 600; ++k) {
        s.x.push_back(u(rng));
        s.y.push_back(2 * u(rng));
        s.r.push_back(ur(rng));
        s.rotation.push_back(0);
    }
    const auto fast = m::geometric_contacts(s, 0.01);
    std::vector<std::array<std::uint32_t, 2>> slow;
    for (std::uint32_t i = 0; i < s.size(); ++i)
        for (std::uint32_t j = i + 1; j < s.size(); ++j)
            if (std::hypot(s.x[j] - s.x[i], s.y[j] - s.y[i]) <= 1.01 * (s.r[i] + s.r[j])) slow.push_back({i, j});
    CHECK(fast == slow);
    CHECK(m::geometric_contacts(lattice(4, 0.01)).size() == 4 * 7 + 3 * 8);  // vertical + horizontal neighbours
}

TEST_CASE("the outline clips circles to the specimen; void ratio is right at the edge", "[measure][localization]") {
    const double r = 0.005;
    const auto s = lattice(20, r);  // 0.2 x 0.4 m
    const auto o = m::outline_of(s, 2 * r);
    CHECK(o.x0() == Approx(0));
    CHECK(o.x1() == Approx(0.2));
    CHECK(o.top == Approx(0.4));
    const double R = 0.03;
    CHECK(o.inside_area({0.1, 0.2, R}) == std::numbers::pi * R * R);
    CHECK(o.inside_area({0.0, 0.2, R}) == Approx(0.5 * std::numbers::pi * R * R).epsilon(2e-3));
    CHECK(o.inside_area({0.0, 0.0, R}) == Approx(0.25 * std::numbers::pi * R * R).epsilon(2e-3));
    // Square packing: e = (4 - pi) / pi, inside and at the edge alike (circles of 20 r, so the
    // lattice discrepancy of the area integral is small).
    const auto fine = lattice(40, 0.0025);
    const auto of = m::outline_of(fine, 0.005);
    const auto g = m::localization_grid(of, 10, 20, 0, 0.05);
    m::localization_sources src;
    const auto pairs = m::geometric_contacts(fine);
    const auto f = m::localization_fields(g, fine, fine, of, pairs, nullptr, nullptr, nullptr, src);
    const double e = (4 - std::numbers::pi) / std::numbers::pi;
    CHECK(f.void_ratio[g.index(5, 10)] == Approx(e).epsilon(0.02));
    CHECK(f.void_ratio[g.index(0, 10)] == Approx(e).epsilon(0.02));  // circle half outside
    CHECK(f.coordination[g.index(5, 10)] == Approx(4).epsilon(0.01));
}

TEST_CASE("a rigid translation gives no shear strain and no pure rotation; a uniform spin gives 2w", "[measure][localization]") {
    const double r = 0.005;
    const auto ref = lattice(20, r);
    auto moved = ref;
    for (auto& x : moved.x) x += 0.003;
    for (auto& y : moved.y) y -= 0.001;
    const auto o = m::outline_of(moved, 2 * r);
    const auto g = m::localization_grid(o, 10, 20, 0, 0.02);
    const auto pairs = m::geometric_contacts(moved);
    m::localization_sources src;
    const auto f = m::localization_fields(g, ref, moved, o, pairs, nullptr, nullptr, nullptr, src);
    const auto gamma = m::shear_strain_field(f);
    for (std::size_t k = 0; k < g.size(); ++k) {
        if (std::isfinite(f.vx[k])) {
            CHECK(f.vx[k] == Approx(0.003));
            CHECK(f.vy[k] == Approx(-0.001));
        }
        if (std::isfinite(gamma.value[k])) CHECK(std::abs(gamma.value[k]) < 1e-12);
        if (std::isfinite(f.apr[k])) CHECK(std::abs(f.apr[k]) < 1e-12);
    }
    auto spun = ref;
    for (auto& w : spun.rotation) w += 0.01;
    const auto fs = m::localization_fields(g, ref, spun, m::outline_of(spun, 2 * r), m::geometric_contacts(spun),
                                           nullptr, nullptr, nullptr, src);
    CHECK(fs.apr[g.index(5, 10)] == Approx(0.02));
}

TEST_CASE("bond breakage counts the failures after the reference state", "[measure][localization]") {
    const auto s = lattice(10, 0.005);
    const auto o = m::outline_of(s, 0.01);
    const auto g = m::localization_grid(o, 5, 10, 0, 0.015);
    const std::vector<m::broken_bond> before{{0.05, 0.05, 1}};
    std::vector<m::broken_bond> after = before;
    after.push_back({0.05, 0.1, 2});
    after.push_back({0.051, 0.1, 3});
    m::localization_sources src;
    const auto f = m::localization_fields(g, s, s, o, m::geometric_contacts(s), &before, &after, nullptr, src);
    CHECK(src.breakage);
    CHECK(src.broken_bonds == 2);
    const auto c = g.circle(g.index(2, 4));  // centre (0.05, 0.09)
    REQUIRE(c.contains(0.05, 0.1));
    CHECK(f.breakage_density[g.index(2, 4)] == Approx(2 / c.area()));
}

TEST_CASE("the stress field takes the shear contact forces into account", "[measure][localization]") {
    // Square lattice of touching discs (radius r, spacing 2r), every contact pressed with fn = F,
    // the horizontal ones also carrying a shear force fs = T. Per disc whose centre is in the circle
    // (spec section 9, compression positive: sigma = -(1 - n) / sum A_p * sum (x_c - x_p) (x) F):
    //   horizontal contacts: branch +-r e_x, force on the disc -+F e_x +- T e_y (force on i is
    //     -fn n + fs t with n = e_x, t = e_y; j receives the opposite)   -> sum_xx = -2 r F, sum_xy = +2 r T
    //   vertical contacts: branch +-r e_y, force -+F e_y (fs = 0)        -> sum_yy = -2 r F
    // so sigma_xx = sigma_yy = c 2 r F and sigma_xy = -c 2 r T, sigma_yx = 0, with c the circle's
    // (1 - n) / sum A_p (about 1 / (4 r^2) per disc: sigma_xx ~ F / 2r). The stored symmetric part is
    // sigma_xy = -(T / 2F) sigma_xx exactly, whatever c; with sigma_xx = sigma_yy, sigma_1 lies at -45 deg.
    const double r = 0.005, F = 1000.0, T = 300.0;
    const auto s = lattice(20, r);
    const auto o = m::outline_of(s, 2 * r);
    const auto g = m::localization_grid(o, 10, 20, 0, 0.04);
    const auto pairs = m::geometric_contacts(s);
    std::vector<m::saved_contact_force> forces;
    for (const auto& p : pairs) {
        const bool horizontal = s.y[p[0]] == s.y[p[1]];
        forces.push_back({s.x[p[0]], s.y[p[0]], s.x[p[1]], s.y[p[1]], F, horizontal ? T : 0.0});
    }
    m::localization_sources src;
    const auto f = m::localization_fields(g, s, s, o, pairs, nullptr, nullptr, &forces, src);
    REQUIRE(src.contacts_matched == pairs.size());
    const auto k = g.index(5, 10);
    CHECK(f.sigma_xx[k] == Approx(F / (2 * r)).epsilon(0.05));
    CHECK(f.sigma_yy[k] == Approx(f.sigma_xx[k]).epsilon(1e-12));
    CHECK(f.sigma_xy[k] == Approx(-T / (2 * F) * f.sigma_xx[k]).epsilon(1e-12));
    CHECK(f.angle_deg[k] == Approx(-45.0).margin(1e-9));
    // Contacts that name their discs by index are used as named, whatever their saved centres
    // (no matching by coordinates): the same field from shifted centres.
    auto indexed = forces;
    for (std::size_t c = 0; c < indexed.size(); ++c) {
        indexed[c].i = std::uint32_t(pairs[c][0]);
        indexed[c].j = std::uint32_t(pairs[c][1]);
        indexed[c].has_index = true;
        indexed[c].xi += 1e-3;  // would match no disc by coordinates
    }
    m::localization_sources by_index;
    const auto fi = m::localization_fields(g, s, s, o, pairs, nullptr, nullptr, &indexed, by_index);
    CHECK(by_index.contacts_matched == pairs.size());
    CHECK(by_index.contacts_unmatched == 0);
    CHECK(fi.sigma_xy[k] == f.sigma_xy[k]);
    CHECK(fi.sigma_xx[k] == f.sigma_xx[k]);
    // An index past the state's discs is refused with the count.
    indexed[0].j = std::uint32_t(s.size());
    CHECK_THROWS_WITH(m::localization_fields(g, s, s, o, pairs, nullptr, nullptr, &indexed, by_index),
                      Catch::Contains("disc index"));
    // Without the shear forces the same contacts give an isotropic tensor.
    for (auto& c : forces) c.fs = 0;
    const auto fn_only = m::localization_fields(g, s, s, o, pairs, nullptr, nullptr, &forces, src);
    CHECK(std::abs(fn_only.sigma_xy[k]) < 1e-9 * fn_only.sigma_xx[k]);
}
