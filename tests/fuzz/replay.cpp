// Replays the checked-in corpus (tests/fuzz/corpus/<reader>/*) through every reader, in the normal
// test suite: each input must be accepted or refused with the library's error; anything else fails.
// Usage: replay CORPUS-DIR
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "readers.hpp"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s corpus-dir\n", argv[0]);
        return 2;
    }
    namespace fs = std::filesystem;
    int failures = 0, inputs = 0;
    for (int r = 0; r < mhbs_fuzz::reader_count; ++r) {
        const fs::path dir = fs::path(argv[1]) / mhbs_fuzz::reader_name(r);
        std::vector<fs::path> files;
        if (fs::is_directory(dir))
            for (const auto& e : fs::directory_iterator(dir)) files.push_back(e.path());
        std::sort(files.begin(), files.end());
        int accepted = 0, refused = 0;
        for (const auto& f : files) {
            std::ifstream in(f, std::ios::binary);
            const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            ++inputs;
            try {
                (mhbs_fuzz::run_reader(r, bytes) ? accepted : refused)++;
            } catch (const std::exception& e) {
                std::printf("FAIL %s: %s: %s\n", mhbs_fuzz::reader_name(r), f.filename().c_str(), e.what());
                ++failures;
            }
        }
        std::printf("%-17s %3zu inputs: %3d accepted, %3d refused with the library's error\n", mhbs_fuzz::reader_name(r),
                    files.size(), accepted, refused);
        if (files.empty()) {
            std::printf("FAIL %s: no corpus\n", mhbs_fuzz::reader_name(r));
            ++failures;
        }
    }
    fs::remove_all(mhbs_fuzz::scratch());
    std::printf("%d passed, %d failed\n", inputs - failures, failures);
    return failures ? 1 : 0;
}
