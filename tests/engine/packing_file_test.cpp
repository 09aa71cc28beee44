// Packing files (io/packing_file.hpp): 17 significant digits make a write-read round trip exact;
// a malformed file is refused with the file name and the line.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <unistd.h>

#include "engine/engine_support.hpp"
#include "mhbs/core/core.hpp"
#include "mhbs/io/packing_file.hpp"
#include "mhbs/scene/scene.hpp"

namespace {

std::string temp_path(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("mhbs_engine_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

void write_text(const std::string& path, const std::string& text) {
    std::ofstream out(path);
    out << text;
}

/// read_packing(path) must throw invalid_parameter("packing file") whose message has `where`.
void check_malformed(const std::string& path, const std::string& where) {
    try {
        (void)mhbs::io::read_packing(path);
        FAIL_CHECK("accepted " << path);
    } catch (const mhbs::invalid_parameter& e) {
        INFO(e.what());
        CHECK(e.name() == "packing file");
        CHECK(std::string(e.what()).find(where) != std::string::npos);
    }
}

}  // namespace

TEST_CASE("packing file round trip is exact", "[engine][io]") {
    // Values with full 53-bit mantissas, both signs and wide exponents.
    auto p = engine_test::random_packing(500, 3e-3, 4.45e-3, 123);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    // The reader refuses an inverted box and discs outside it or overlapping, so the extreme values
    // sit in a valid scene: a box edge at -0.0 and 3.0000000000000004, a centre at 9.87654321e-200,
    // a radius of 1e-300, all above the packing.
    p.box_x0 = -std::abs(u(rng)) * 1e-3;
    p.box_y0 = -0.0;
    p.box_x1 += std::abs(u(rng));
    p.box_y1 = 3.0000000000000004;
    p.add(p.box_x1 / 3.0, 1.0 + 2.0 / 7.0, 0.1);
    p.add(9.87654321e-200, 2.5, 1e-300);
    const auto path = temp_path("round_trip.txt");
    mhbs::io::write_packing(path, p);
    const auto q = mhbs::io::read_packing(path);
    REQUIRE(q.size() == p.size());
    CHECK(q.x == p.x);
    CHECK(q.y == p.y);
    CHECK(q.r == p.r);
    CHECK(q.box_x0 == p.box_x0);
    CHECK(q.box_y0 == p.box_y0);
    CHECK(q.box_x1 == p.box_x1);
    CHECK(q.box_y1 == p.box_y1);
    std::filesystem::remove(path);
}

TEST_CASE("malformed packing files name the file and the line", "[engine][io]") {
    const auto path = temp_path("bad.txt");
    // Line 5 lacks the radius.
    write_text(path, "# mhbs packing 1\nbox 0 0 1 1\ndiscs 2\n0.1 0.1 0.01\n0.2 0.2\n");
    check_malformed(path, path + ":5");
    // A number that is not one.
    write_text(path, "# mhbs packing 1\nbox 0 0 1 1\ndiscs 1\n0.1 abc 0.01\n");
    check_malformed(path, path + ":4");
    // A bad first header line.
    write_text(path, "# mhbs packing 1\nbox 0 0 one 1\ndiscs 1\n0.1 0.1 0.01\n");
    check_malformed(path, path + ":2");
    // A bad header line after a good one.
    write_text(path, "# mhbs packing 1\nbox 0 0 1 1\ndiscs two\n0.1 0.1 0.01\n");
    check_malformed(path, path + ":3");
    // Counts that disagree, and missing headers, name the file.
    write_text(path, "# mhbs packing 1\nbox 0 0 1 1\ndiscs 3\n0.1 0.1 0.01\n");
    check_malformed(path, path);
    write_text(path, "0.1 0.1 0.01\n");
    check_malformed(path, path);
    check_malformed(temp_path("does_not_exist.txt"), "does_not_exist.txt");
    // Values no specimen can have: a negative or zero radius, a non-finite number (strtod reads
    // "inf" and "nan"), an empty or inverted box, a negative or huge disc count.
    write_text(path, "# mhbs packing 1\nbox 0 0 1 1\ndiscs 1\n0.1 0.1 -0.01\n");
    check_malformed(path, path + ":4: a disc needs");
    write_text(path, "# mhbs packing 1\nbox 0 0 1 1\ndiscs 1\n0.1 0.1 0\n");
    check_malformed(path, path + ":4: a disc needs");
    write_text(path, "# mhbs packing 1\nbox 0 0 1 1\ndiscs 1\n1e400 0.1 0.01\n");
    check_malformed(path, path + ":4");
    write_text(path, "# mhbs packing 1\nbox 0 0 0 1\ndiscs 1\n0.1 0.1 0.01\n");
    check_malformed(path, path + ":2: the box");
    write_text(path, "# mhbs packing 1\nbox 0 0 1 1\ndiscs -5\n0.1 0.1 0.01\n");
    check_malformed(path, path + ":3: the disc count -5");
    write_text(path, "# mhbs packing 1\nbox 0 0 1 1\ndiscs 99999999999\n");
    check_malformed(path, path + ":3: the disc count 99999999999");
    // Two discs in one place: refused by the reader, before a run would write anything.
    write_text(path, "# mhbs packing 1\nbox 0 0 1 1\ndiscs 3\n0.5 0.5 0.01\n0.2 0.2 0.01\n0.5 0.5 0.01\n");
    check_malformed(path, "discs 0 and 2 overlap by more than the smaller radius");
    std::filesystem::remove(path);
}
