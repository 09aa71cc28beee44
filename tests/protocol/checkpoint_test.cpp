// Checkpoint files and archives (core/archive.hpp, protocol/checkpoint.hpp): round trips, the
// refusals a resume must make, and a simulation continued from its saved state. The killed-and-
// resumed biaxial runs are tests/scripts/resume_bit_exact.sh.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

#include "engine/engine_support.hpp"
#include "mhbs/core/archive.hpp"
#include "mhbs/core/state_hash.hpp"
#include "mhbs/protocol/biaxial_protocol.hpp"
#include "mhbs/protocol/checkpoint.hpp"
#include "mhbs/scene/scenes.hpp"

namespace fs = std::filesystem;
namespace p = mhbs::protocol;

namespace {

fs::path fresh_dir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("mhbs_checkpoint_test_" + std::to_string(::getpid())) / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

std::string read_all(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void write_all(const fs::path& f, const std::string& s) { std::ofstream(f, std::ios::binary) << s; }

struct sample {
    double a = 0;
    std::vector<int> v;
    std::string s;
    std::optional<std::vector<double>> o;
    template <class Ar>
    void serialize(Ar& ar) {
        ar(a)(v)(s)(o);
    }
};

}  // namespace

TEST_CASE("archives round-trip and refuse damaged bytes without a huge allocation", "[protocol][checkpoint]") {
    sample in{2.5, {1, 2, 3}, "membrane", std::vector<double>{0.1, -0.0}};
    mhbs::archive_writer w;
    w(in)(std::uint8_t(7));
    sample out;
    std::uint8_t tail = 0;
    mhbs::archive_reader r(w.bytes(), "test");
    r(out)(tail);
    CHECK(r.done());
    CHECK(out.a == 2.5);
    CHECK(out.v == in.v);
    CHECK(out.s == "membrane");
    REQUIRE(out.o);
    CHECK(std::signbit((*out.o)[1]));  // bytes, not text: -0.0 stays -0.0
    CHECK(tail == 7);
    // Truncated: an error naming the source, never a read past the end.
    const std::string cut = w.bytes().substr(0, w.bytes().size() - 5);
    mhbs::archive_reader rc(cut, "cut archive");
    CHECK_THROWS_WITH(rc(out)(tail),
                      Catch::Contains("cut archive") && (Catch::Contains("bytes needed") || Catch::Contains("exceeds")));
    // A count of 2^60 elements in a few bytes is refused before any allocation.
    mhbs::archive_writer huge;
    huge(std::uint64_t(1) << 60);
    std::vector<double> big;
    mhbs::archive_reader rh(huge.bytes(), "huge");
    CHECK_THROWS_WITH(rh(big), Catch::Contains("exceeds"));
}

TEST_CASE("checkpoint files: atomic, the newest two kept, each refusal names its cause", "[protocol][checkpoint]") {
    const auto dir = fresh_dir("files");
    const std::string body = "the state of a run";
    for (std::uint64_t k = 1; k <= 4; ++k) p::write_checkpoint(dir.string(), k, "scene_a", body + std::to_string(k), 2);
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    CHECK(names == std::vector<std::string>{"checkpoint_000003.bin", "checkpoint_000004.bin"});
    const auto newest = dir / "checkpoint_000004.bin";
    const auto f = p::read_checkpoint(newest.string(), "scene_a");
    CHECK(f.sequence == 4);
    CHECK(f.body == body + "4");
    CHECK(f.scene == "scene_a");
    CHECK_THROWS_WITH(p::read_checkpoint(newest.string(), "scene_b"), Catch::Contains("is of scene type 'scene_a'"));

    // One byte of the body changed: the checksum refuses it.
    std::string bytes = read_all(newest);
    bytes[bytes.size() - 2] ^= 1;
    write_all(dir / "flipped.bin", bytes);
    CHECK_THROWS_WITH(p::read_checkpoint((dir / "flipped.bin").string(), "scene_a"), Catch::Contains("checksum"));
    // Cut short, and not a checkpoint at all.
    write_all(dir / "cut.bin", read_all(newest).substr(0, 60));
    CHECK_THROWS_WITH(p::read_checkpoint((dir / "cut.bin").string(), "scene_a"),
                      Catch::Contains("truncated") || Catch::Contains("bytes needed"));
    write_all(dir / "text.bin", "x,y,r\n0,0,1\n");
    CHECK_THROWS_WITH(p::read_checkpoint((dir / "text.bin").string(), "scene_a"), Catch::Contains("not an mhbs checkpoint"));
    // Another library version: same layout, other version string.
    mhbs::archive_writer head;
    head(std::string(p::checkpoint_magic))(p::checkpoint_format)(std::string("0.0.9"))(std::string("scene_a"));
    head(std::uint64_t(1))(std::uint64_t(body.size()))(mhbs::fnv1a64(body));
    write_all(dir / "old.bin", head.bytes() + body);
    CHECK_THROWS_WITH(p::read_checkpoint((dir / "old.bin").string(), "scene_a"), Catch::Contains("was written by mhbs 0.0.9"));

    // The newest damaged: the older one is used, and the report says both.
    write_all(newest, bytes);
    std::vector<std::string> report;
    const auto used = p::newest_valid_checkpoint(dir.string(), "scene_a", report);
    CHECK(used.sequence == 3);
    REQUIRE(report.size() == 2);
    CHECK(report[0].find("checksum") != std::string::npos);
    CHECK(report[1].find("checkpoint 3") != std::string::npos);
}

TEST_CASE("a simulation read back from its saved state continues bit for bit", "[protocol][checkpoint]") {
    using scene = mhbs::mh_bonded_scene<double>;
    const auto discs = engine_test::random_packing(800, 3e-3, 4.45e-3, 5);
    scene::settings s;
    s.neighbours.skin = 2e-4;  // rebuilds during the run, so the saved contact list matters
    s.contact.bond = mhbs::contact::hydrate_bond::parameters::from(mhbs::hydrate_properties<mhbs::paper_phase>(274, 10e6));
    const auto walls = mhbs::boundary::rigid_walls::box(-5e-3, -5e-3, discs.box_x1 + 5e-3, discs.box_y1 + 5e-3);
    scene a(s, walls, discs);
    a.form_bonds();
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> v(-0.3, 0.3);
    for (std::size_t k = 0; k < a.particles().size(); ++k) a.particles().vx[k] = v(rng);
    a.run(300);
    mhbs::archive_writer w;
    w(a);
    scene b(s, walls, discs);  // built anew, then given the saved state
    mhbs::archive_reader r(w.bytes(), "saved simulation");
    r(b);
    CHECK(r.done());
    a.run(700);
    b.run(700);
    CHECK(mhbs::state_hash(a.particles()) == mhbs::state_hash(b.particles()));
    CHECK(a.step_count() == b.step_count());
    CHECK(a.rebuild_count() == b.rebuild_count());
    CHECK(a.bonds().events.size() == b.bonds().events.size());
    CHECK(a.bonds().broken_total() > 0);  // the run did break bonds, so the log was carried too
}

TEST_CASE("a biaxial checkpoint is refused by another scene type and by other settings", "[protocol][checkpoint]") {
    const auto dir = fresh_dir("biaxial");
    p::biaxial_settings s;
    s.specimen = mhbs::specimen::generation_settings::for_particles(100);
    s.strain_rate = 2.0;
    s.max_strain = 0.002;
    s.sample_strain = 2e-4;
    s.threads = 1;
    p::checkpoint_settings ck;
    ck.directory = (dir / "checkpoints").string();
    ck.every_strain = 0.001;
    const auto full = p::biaxial_test(s).run({}, ck);
    std::vector<std::string> report;
    const auto f = p::newest_valid_checkpoint(ck.directory, p::biaxial_test::scene_name(), report);
    CHECK(p::biaxial_test::settings_of(f).max_strain == 0.002);
    // The same test resumed from its checkpoint ends with the same rows.
    const auto resumed = p::biaxial_test(s).resume(f, {}, ck);
    REQUIRE(resumed.history.size() == full.history.size());
    CHECK(resumed.history.back().q == full.history.back().q);
    CHECK(resumed.steps == full.steps);
    auto rigid = s;
    rigid.sides = p::side_choice::rigid_walls;
    CHECK_THROWS_WITH(p::rigid_biaxial_test(rigid).resume(f, {}, ck), Catch::Contains("is of scene type 'mh_biaxial<double>'"));
    auto other = s;
    other.confining = 2e6;
    CHECK_THROWS_WITH(p::biaxial_test(other).resume(f, {}, ck), Catch::Contains("other settings"));
    auto more_threads = s;
    more_threads.threads = 2;  // the thread count may change
    CHECK(p::biaxial_test(more_threads).resume(f, {}, ck).history.back().q == full.history.back().q);
}
