// One entry point per reader of hostile input, shared by the libFuzzer targets (fuzz_target.cpp,
// built with clang by scripts/fuzz.sh) and the corpus replay of the normal test suite (replay.cpp).
// A reader may accept its input or refuse it with the library's own error (mhbs::error, or the
// command line's usage_error): both are fine. Anything else (a crash, a sanitizer report, another
// exception type, a hang) is a bug the fuzzer or the replay reports.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <unistd.h>
#include <vector>

#include "../../examples/common/biaxial_cli.hpp"
#include "mhbs/io/packing_file.hpp"
#include "mhbs/measure/result_folder.hpp"
#include "mhbs/measure/strength_envelope.hpp"
#include "mhbs/protocol/biaxial_protocol.hpp"
#include "mhbs/protocol/checkpoint.hpp"

namespace mhbs_fuzz {

enum reader : int { packing_file, particles_csv, broken_bonds_csv, contacts_csv, summary_json, checkpoint_file,
                    checkpoint_body, command_line, reader_count };

inline const char* reader_name(int r) {
    static const char* names[] = {"packing_file", "particles_csv", "broken_bonds_csv", "contacts_csv", "summary_json",
                                  "checkpoint_file", "checkpoint_body", "command_line"};
    return r >= 0 && r < reader_count ? names[r] : "?";
}

/// A folder of this process for the files a reader reads.
inline const std::filesystem::path& scratch() {
    static const auto dir = [] {
        auto d = std::filesystem::temp_directory_path() / ("mhbs_fuzz_" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

inline std::string put(const std::string& name, std::string_view bytes) {
    const auto path = (scratch() / name).string();
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
    return path;
}

/// Runs one input through reader `r`; returns true when it was accepted, false when refused with
/// the library's error. Other exceptions propagate.
inline bool run_reader(int r, std::string_view bytes) {
    namespace m = mhbs::measure;
    namespace p = mhbs::protocol;
    const std::string dir = scratch().string();
    try {
        switch (r) {
            case packing_file: (void)mhbs::io::read_packing(put("packing.txt", bytes)); break;
            case particles_csv: put("particles_O.csv", bytes); (void)m::read_disc_state(dir, 'O'); break;
            case broken_bonds_csv: put("broken_bonds_O.csv", bytes); (void)m::read_broken_bonds(dir, 'O'); break;
            case contacts_csv: put("contacts_O.csv", bytes); (void)m::read_contact_forces(dir, 'O'); break;
            case summary_json: put("summary.json", bytes); (void)m::read_biaxial_summary(dir); break;
            case checkpoint_file:
            case checkpoint_body: {
                p::checkpoint_file f;
                if (r == checkpoint_file) {
                    f = p::read_checkpoint(put("checkpoint_000001.bin", bytes), "");
                } else {
                    f.path = "fuzzed body";
                    f.scene = p::biaxial_test::scene_name();
                    f.body = std::string(bytes);
                }
                auto s = p::biaxial_test::settings_of(f);
                if (s.packing_file.size() > 4096) return false;
                s.threads = 1;
                s.specimen.threads = 1;
                if (f.scene == p::rigid_biaxial_test::scene_name()) {
                    s.sides = p::side_choice::rigid_walls;
                    p::rigid_biaxial_test(s).check(f);
                } else {
                    p::biaxial_test(s).check(f);
                }
                break;
            }
            case command_line: {
                // One argument per line, as a shell would split them.
                std::vector<std::string> words{"biaxial"};
                std::string word;
                for (char c : bytes) {
                    if (c == '\n') words.push_back(std::exchange(word, {}));
                    else word += c;
                }
                if (!word.empty()) words.push_back(word);
                std::vector<char*> argv;
                for (auto& w : words) argv.push_back(w.data());
                auto args = mhbs_examples::biaxial_cli::make_arguments();
                args.parse(int(argv.size()), argv.data());
                auto s = mhbs_examples::biaxial_cli::settings_from(args);
                s.validate();
                (void)p::biaxial_test(s);  // checks the hydrate state as a run would, before any work
                break;
            }
            default: break;
        }
        return true;
    } catch (const mhbs::error&) {
        return false;
    } catch (const mhbs_examples::usage_error&) {
        return false;
    }
}

}  // namespace mhbs_fuzz
