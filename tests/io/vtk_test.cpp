// VTK output (io/vtk.hpp) and its hook in the biaxial result folder (protocol/biaxial_output.hpp):
// the files parse back as well-formed XML, counts and values round-trip, the .pvd lists every frame,
// bad input is refused with invalid_parameter.
#include <unistd.h>  // getpid: one scratch folder per test process (ctest runs them side by side)

#include <catch2/catch.hpp>

#include <array>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "mhbs/io/vtk.hpp"
#include "mhbs/measure/band_evolution.hpp"
#include "mhbs/measure/result_folder.hpp"
#include "mhbs/protocol/biaxial_output.hpp"

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct scratch_dir {
    fs::path path;
    explicit scratch_dir(const std::string& name)
        : path(fs::temp_directory_path() / ("mhbs_vtk_test_" + name + "_" + std::to_string(::getpid()))) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~scratch_dir() { fs::remove_all(path); }
    [[nodiscard]] std::string file(const std::string& name) const { return (path / name).string(); }
};

// A strict little XML reader for the files under test: one root, every element closed in order,
// attribute values quoted, only the five predefined entities, no stray '<' or '&'. Throws
// std::runtime_error on anything else.
struct xml_element {
    std::string name;
    std::map<std::string, std::string> attributes;
    std::string text;
    std::vector<xml_element> children;

    [[nodiscard]] const xml_element& child(const std::string& n, std::size_t nth = 0) const {
        for (const auto& c : children)
            if (c.name == n && nth-- == 0) return c;
        throw std::runtime_error("no child " + n + " in " + name);
    }
    [[nodiscard]] const xml_element* array(const std::string& array_name) const {
        for (const auto& c : children)
            if (c.name == "DataArray" && c.attributes.count("Name") && c.attributes.at("Name") == array_name) return &c;
        return nullptr;
    }
    [[nodiscard]] std::vector<double> numbers() const {
        std::istringstream in(text);
        std::vector<double> v;
        double x;
        while (in >> x) v.push_back(x);
        if (!in.eof()) throw std::runtime_error("non-numeric text in " + name);
        return v;
    }
};

class xml_reader {
public:
    explicit xml_reader(std::string s) : s_(std::move(s)) {}

    xml_element document() {
        skip_space();
        if (s_.compare(p_, 5, "<?xml") == 0) {
            p_ = s_.find("?>", p_);
            if (p_ == std::string::npos) fail("unterminated prolog");
            p_ += 2;
        }
        skip_space();
        xml_element root = element();
        skip_space();
        if (p_ != s_.size()) fail("content after the root element");
        return root;
    }

private:
    std::string s_;
    std::size_t p_ = 0;

    [[noreturn]] void fail(const std::string& why) const {
        throw std::runtime_error("XML error at " + std::to_string(p_) + ": " + why);
    }
    void skip_space() {
        while (p_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[p_]))) ++p_;
    }
    std::string name() {
        const std::size_t a = p_;
        while (p_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[p_])) || s_[p_] == '_' || s_[p_] == ':' ||
                                  s_[p_] == '-' || s_[p_] == '.'))
            ++p_;
        if (a == p_) fail("expected a name");
        return s_.substr(a, p_ - a);
    }
    std::string unescape(const std::string& t) const {
        std::string out;
        for (std::size_t k = 0; k < t.size(); ++k) {
            if (t[k] == '<') fail("'<' in text");
            if (t[k] != '&') {
                out += t[k];
                continue;
            }
            static const std::array<std::pair<const char*, char>, 5> entities{
                {{"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}}};
            bool known = false;
            for (const auto& [e, c] : entities)
                if (t.compare(k, std::string(e).size(), e) == 0) {
                    out += c;
                    k += std::string(e).size() - 1;
                    known = true;
                    break;
                }
            if (!known) fail("unknown entity");
        }
        return out;
    }
    xml_element element() {
        if (s_[p_] != '<') fail("expected '<'");
        ++p_;
        xml_element e;
        e.name = name();
        while (true) {
            skip_space();
            if (p_ >= s_.size()) fail("unterminated tag");
            if (s_.compare(p_, 2, "/>") == 0) {
                p_ += 2;
                return e;
            }
            if (s_[p_] == '>') {
                ++p_;
                break;
            }
            const std::string key = name();
            skip_space();
            if (s_[p_] != '=') fail("expected '=' after attribute " + key);
            ++p_;
            skip_space();
            if (s_[p_] != '"' && s_[p_] != '\'') fail("unquoted attribute " + key);
            const char q = s_[p_++];
            const std::size_t end = s_.find(q, p_);
            if (end == std::string::npos) fail("unterminated attribute");
            if (e.attributes.count(key)) fail("duplicate attribute " + key);
            e.attributes[key] = unescape(s_.substr(p_, end - p_));
            p_ = end + 1;
        }
        while (true) {
            const std::size_t lt = s_.find('<', p_);
            if (lt == std::string::npos) fail("element " + e.name + " not closed");
            e.text += unescape(s_.substr(p_, lt - p_));
            p_ = lt;
            if (s_.compare(p_, 2, "</") == 0) {
                p_ += 2;
                if (name() != e.name) fail("mismatched end tag of " + e.name);
                skip_space();
                if (s_[p_] != '>') fail("bad end tag");
                ++p_;
                return e;
            }
            e.children.push_back(element());
        }
    }
};

xml_element parse_file(const std::string& path) { return xml_reader(slurp(path)).document(); }

std::size_t attribute_count(const xml_element& e, const char* key) { return std::stoul(e.attributes.at(key)); }

}  // namespace

TEST_CASE("vtk discs file parses back with every point array", "[io][vtk]") {
    scratch_dir dir("discs");
    // 0.1 has no exact binary form: the shortest round-trip text must still give the same double.
    const std::vector<double> x{0.1, 0.25, -3.5e-3}, y{0.2, 1.0 / 3.0, 7.0}, r{3e-3, 4e-3, 4.45e-3};
    const std::vector<double> vx{1, -2, 0.5}, vy{0, 1e-9, -7}, w{0.3, -0.1, 12.5}, rot{0, 6.283185307179586, -1};
    const std::vector<std::uint32_t> colour{0, 3, 2};
    mhbs::io::vtk_discs d{x, y, r, vx, vy, w, rot, colour};
    mhbs::io::write_vtk_discs(dir.file("p.vtp"), d);
    CHECK_FALSE(fs::exists(dir.file("p.vtp.tmp")));

    const auto doc = parse_file(dir.file("p.vtp"));
    REQUIRE(doc.name == "VTKFile");
    CHECK(doc.attributes.at("type") == "PolyData");
    const auto& piece = doc.child("PolyData").child("Piece");
    CHECK(attribute_count(piece, "NumberOfPoints") == 3);
    CHECK(attribute_count(piece, "NumberOfVerts") == 3);
    CHECK(attribute_count(piece, "NumberOfLines") == 0);

    const auto points = piece.child("Points").child("DataArray").numbers();
    REQUIRE(points.size() == 9);
    for (std::size_t k = 0; k < 3; ++k) {
        CHECK(points[3 * k] == x[k]);  // exact: shortest round-trip form
        CHECK(points[3 * k + 1] == y[k]);
        CHECK(points[3 * k + 2] == 0.0);
    }
    const auto& pd = piece.child("PointData");
    CHECK(pd.attributes.at("Scalars") == "radius");
    CHECK(pd.attributes.at("Vectors") == "velocity");
    REQUIRE(pd.array("radius"));
    CHECK(pd.array("radius")->numbers() == r);
    const auto vel = pd.array("velocity")->numbers();
    CHECK(pd.array("velocity")->attributes.at("NumberOfComponents") == "3");
    CHECK(vel == std::vector<double>{1, 0, 0, -2, 1e-9, 0, 0.5, -7, 0});
    CHECK(pd.array("spin")->numbers() == w);
    CHECK(pd.array("rotation")->numbers() == rot);
    CHECK(pd.array("colour")->attributes.at("type") == "Int32");
    CHECK(pd.array("colour")->numbers() == std::vector<double>{0, 3, 2});

    const auto& verts = piece.child("Verts");
    CHECK(verts.array("connectivity")->numbers() == std::vector<double>{0, 1, 2});
    CHECK(verts.array("offsets")->numbers() == std::vector<double>{1, 2, 3});
}

TEST_CASE("vtk contact and bond lines carry their cell data", "[io][vtk]") {
    scratch_dir dir("links");
    const std::vector<double> x{0, 1, 2, 3}, y{0, 0, 1, 1};
    const std::vector<std::array<std::uint32_t, 2>> pairs{{0, 1}, {1, 2}, {2, 3}};
    const std::vector<double> fn{1500.5, -20, 0}, fs{3, 0, 1e-12};
    mhbs::io::write_vtk_links(dir.file("c.vtp"), x, y, pairs, {{"fn", fn}, {"fs", fs}});
    const auto piece = parse_file(dir.file("c.vtp")).child("PolyData").child("Piece");
    CHECK(attribute_count(piece, "NumberOfPoints") == 4);
    CHECK(attribute_count(piece, "NumberOfVerts") == 0);
    CHECK(attribute_count(piece, "NumberOfLines") == 3);
    const auto& lines = piece.child("Lines");
    CHECK(lines.array("connectivity")->numbers() == std::vector<double>{0, 1, 1, 2, 2, 3});
    CHECK(lines.array("offsets")->numbers() == std::vector<double>{2, 4, 6});
    CHECK(piece.child("CellData").array("fn")->numbers() == fn);
    CHECK(piece.child("CellData").array("fs")->numbers() == fs);

    const std::vector<double> intact{1, 0, 0}, mode{0, 1, 4};
    mhbs::io::write_vtk_links(dir.file("b.vtp"), x, y, pairs, {{"intact", intact, 1, true}, {"failure_mode", mode, 1, true}});
    const auto bonds = parse_file(dir.file("b.vtp")).child("PolyData").child("Piece").child("CellData");
    CHECK(bonds.array("failure_mode")->attributes.at("type") == "Int32");
    CHECK(bonds.array("failure_mode")->numbers() == mode);
    CHECK(bonds.array("intact")->numbers() == intact);
}

TEST_CASE("vtk writer refuses wrong lengths, indices and non-finite values", "[io][vtk]") {
    const std::vector<double> x{0, 1}, y{0, 1}, r{1, 1}, nan_r{1, NAN}, short_r{1};
    const std::vector<std::array<std::uint32_t, 2>> bad{{0, 2}};
    CHECK_THROWS_AS(mhbs::io::vtk_discs_xml({x, y, short_r}), mhbs::invalid_parameter);
    CHECK_THROWS_AS(mhbs::io::vtk_discs_xml({x, y, nan_r}), mhbs::invalid_parameter);
    CHECK_THROWS_AS(mhbs::io::vtk_links_xml(x, y, bad, {}), mhbs::invalid_parameter);
    const std::vector<double> half{0.5};
    CHECK_THROWS_AS(mhbs::io::vtk_links_xml(x, y, std::vector<std::array<std::uint32_t, 2>>{{0, 1}}, {{"mode", half, 1, true}}),
                    mhbs::invalid_parameter);
    try {
        (void)mhbs::io::vtk_discs_xml({x, y, short_r});
        FAIL("no exception");
    } catch (const mhbs::invalid_parameter& e) {
        CHECK(std::string(e.what()).find("radius") != std::string::npos);  // names the array and the length wanted
        CHECK(std::string(e.what()).find("exactly 2") != std::string::npos);
    }
}

TEST_CASE("pvd collection is rewritten whole and lists every frame in time order", "[io][vtk]") {
    scratch_dir dir("pvd");
    mhbs::io::vtk_collection c(dir.file("series.pvd"));
    c.add(0.01, "f_0001.vtp");
    c.add(0.0, "f_0000.vtp");
    c.add(0.02, "f&<0002>.vtp");  // escaped in the attribute
    c.add(0.015, "f_0001.vtp");   // the same file again: moved, not duplicated
    CHECK_FALSE(fs::exists(dir.file("series.pvd.tmp")));
    const auto doc = parse_file(dir.file("series.pvd"));
    CHECK(doc.attributes.at("type") == "Collection");
    const auto& sets = doc.child("Collection").children;
    REQUIRE(sets.size() == 3);
    CHECK(sets[0].attributes.at("file") == "f_0000.vtp");
    CHECK(sets[1].attributes.at("file") == "f_0001.vtp");
    CHECK(std::stod(sets[1].attributes.at("timestep")) == 0.015);
    CHECK(sets[2].attributes.at("file") == "f&<0002>.vtp");
    CHECK_THROWS_AS(c.add(NAN, "x.vtp"), mhbs::invalid_parameter);
}

namespace {

// A 2 x 2 specimen snapshot with one contact and two bonds (one broken in mode 3).
mhbs::protocol::specimen_snapshot small_snapshot(char state, double eps, double shift) {
    mhbs::protocol::specimen_snapshot s;
    s.state = state;
    s.eps_a = eps;
    s.x = {0.005 + shift, 0.015 + shift, 0.005, 0.015};
    s.y = {0.005, 0.005, 0.015, 0.015};
    s.r = {0.005, 0.005, 0.005, 0.005};
    s.rotation = {0.1 * eps, 0, 0, -0.2};
    s.vx = {1, 2, 3, 4};
    s.vy = {0, 0, 0, 0};
    s.w = {0.5, 0, 0, 0};
    s.bottom = 0;
    s.top = 0.02;
    s.contact_pairs = {{0, 1}};
    s.contact_forces = {{10.0, -2.5}};
    s.bond_pairs = {{0, 2}, {1, 3}};
    s.bond_modes = {0, 3};
    s.broken_bonds = {{0.015, 0.01, 3}};
    return s;
}

}  // namespace

TEST_CASE("biaxial output writes VTK at named states and a frame series indexed by .pvd", "[io][vtk][protocol]") {
    scratch_dir dir("biaxial");
    mhbs::protocol::biaxial_settings settings;
    mhbs::protocol::biaxial_output out(dir.path.string(), settings);
    CHECK_THROWS_AS(out.set_frame_strain(-0.001), mhbs::invalid_parameter);
    CHECK_THROWS_AS(out.set_frame_strain(settings.max_strain * 2), mhbs::invalid_parameter);
    out.set_frame_strain(0.005);
    auto obs = out.observer();
    mhbs::protocol::biaxial_result res;
    obs.snapshot(small_snapshot('O', 0.0, 0.0), res);  // named state O, and frame 0
    // The protocol reaches frames through the observer's hook.
    REQUIRE(obs.frame);
    CHECK(obs.frame_strain == 0.005);
    obs.frame(small_snapshot('F', 0.005, 1e-4), res);
    out.write_frame(small_snapshot('F', 0.0101, 2e-4));
    obs.snapshot(small_snapshot('C', 0.02, 3e-4), res);
    CHECK(out.frames_written() == 3);

    const std::string vtk = dir.file("vtk");
    for (const char* f : {"particles_O.vtp", "contacts_O.vtp", "bonds_O.vtp", "particles_C.vtp", "particles_0000.vtp",
                          "particles_0002.vtp", "contacts_0002.vtp", "bonds_0002.vtp"})
        CHECK(fs::exists(vtk + "/" + f));
    for (const auto& e : fs::directory_iterator(vtk)) CHECK(e.path().extension() != ".tmp");

    // The pvd lists every frame, with its axial strain as the timestep.
    const auto sets = parse_file(vtk + "/particles.pvd").child("Collection").children;
    REQUIRE(sets.size() == 3);
    const std::array<double, 3> eps{0.0, 0.005, 0.0101};
    for (std::size_t k = 0; k < 3; ++k) {
        CHECK(sets[k].attributes.at("file") == fmt::format("particles_{:04d}.vtp", k));
        CHECK(std::stod(sets[k].attributes.at("timestep")) == eps[k]);
    }
    CHECK(parse_file(vtk + "/states.pvd").child("Collection").children.size() == 2);  // O, C

    // The state's contact file carries the full contact force (fn and fs), read back by localization.
    bool with_shear = false;
    const auto contacts = mhbs::measure::read_contact_forces(dir.path.string(), 'C', nullptr, &with_shear);
    CHECK(with_shear);
    REQUIRE(contacts.size() == 1);
    CHECK(contacts[0].fn == 10.0);
    CHECK(contacts[0].fs == -2.5);
    CHECK(contacts[0].xj == 0.015 + 3e-4);

    // Frame 2's files: four discs with the mosaic id, one contact with fn and fs, two bonds.
    const auto p2 = parse_file(vtk + "/particles_0002.vtp").child("PolyData").child("Piece");
    CHECK(attribute_count(p2, "NumberOfPoints") == 4);
    CHECK(p2.child("Points").child("DataArray").numbers()[0] == 0.005 + 2e-4);
    CHECK(p2.child("PointData").array("colour")->numbers().size() == 4);
    CHECK(p2.child("PointData").array("spin")->numbers()[0] == 0.5);
    const auto c2 = parse_file(vtk + "/contacts_0002.vtp").child("PolyData").child("Piece");
    CHECK(attribute_count(c2, "NumberOfLines") == 1);
    CHECK(c2.child("CellData").array("fs")->numbers() == std::vector<double>{-2.5});
    const auto b2 = parse_file(vtk + "/bonds_0002.vtp").child("PolyData").child("Piece");
    CHECK(b2.child("CellData").array("failure_mode")->numbers() == std::vector<double>{0, 3});
    CHECK(b2.child("CellData").array("intact")->numbers() == std::vector<double>{1, 0});

    // The CSV frame series reads back through measure::read_frame_series.
    const auto frames = mhbs::measure::read_frame_series(dir.path.string());
    REQUIRE(frames.size() == 3);
    CHECK(frames[1].eps_a == 0.005);
    CHECK(frames[2].discs.x[1] == 0.015 + 2e-4);
    CHECK(frames[2].discs.rotation[0] == 0.1 * 0.0101);
}
