// Checkpoint files of a biaxial run (docs/biaxial.md, "Long runs in resumable pieces").
//
// One file per checkpoint, checkpoints/checkpoint_<sequence>.bin in the run folder, written
// atomically (temporary file, flush, rename); only the newest `keep` stay. A file is a header
// (magic, format, library version, the scene type's name, sequence number, body size, FNV-1a
// checksum of the body) and the body (core/archive.hpp). A file of another format, version or
// scene type, or whose checksum does not match, is refused with an error naming the cause.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "mhbs/core/archive.hpp"
#include "mhbs/core/error.hpp"
#include "mhbs/core/version.hpp"

namespace mhbs::protocol {

/// When a run writes checkpoints (none by default).
struct checkpoint_settings {
    std::string directory;          // where the files go; empty: no checkpoints
    double every_strain = 0;        // during shear: one each time the axial strain grows by this much (0: none)
    std::int64_t every_steps = 0;   // during consolidation: one every this many steps (0: none)
    int keep = 2;                   // files kept, newest first

    void validate() const {
        require_in_closed("checkpoint.every_strain", every_strain, 0.0, 0.5);
        require_non_negative("checkpoint.every_steps", double(every_steps));
        require_in_closed("checkpoint.keep", double(keep), 1.0, 100.0);
    }
    template <class Ar>
    void serialize(Ar& ar) {
        ar(every_strain)(every_steps)(keep);
    }
};

inline constexpr std::uint32_t checkpoint_format = 2;  // 2: the holds record their decay (loading.hpp)
inline constexpr std::string_view checkpoint_magic = "mhbs-checkpoint";

struct checkpoint_file {
    std::string path;
    std::uint64_t sequence = 0;
    std::string scene;  // the scene type's name it was written by
    std::string body;
};

namespace detail {

inline std::string checkpoint_name(std::uint64_t sequence) { return fmt::format("checkpoint_{:06d}.bin", sequence); }

/// Checkpoint files of `directory`, oldest first.
inline std::vector<std::pair<std::uint64_t, std::filesystem::path>> checkpoint_files(const std::string& directory) {
    std::vector<std::pair<std::uint64_t, std::filesystem::path>> found;
    std::error_code ec;
    if (!std::filesystem::is_directory(directory, ec)) return found;
    for (const auto& e : std::filesystem::directory_iterator(directory, ec)) {
        const std::string name = e.path().filename().string();
        unsigned long long n = 0;
        char tail = 0;
        if (std::sscanf(name.c_str(), "checkpoint_%llu.bi%c", &n, &tail) == 2 && tail == 'n' &&
            name == checkpoint_name(n))
            found.emplace_back(n, e.path());
    }
    std::sort(found.begin(), found.end());
    return found;
}

}  // namespace detail

/// Writes checkpoint `sequence` of scene type `scene` atomically, then removes all but the newest
/// `keep` files. Returns the path.
inline std::string write_checkpoint(const std::string& directory, std::uint64_t sequence, std::string_view scene,
                                    const std::string& body, int keep) {
    std::filesystem::create_directories(directory);
    archive_writer head;
    head(std::string(checkpoint_magic))(checkpoint_format)(std::string(library_version))(std::string(scene));
    head(sequence)(std::uint64_t(body.size()))(fnv1a64(body));
    const std::string path = (std::filesystem::path(directory) / detail::checkpoint_name(sequence)).string();
    const std::string tmp = path + ".tmp";
    {
        std::FILE* f = std::fopen(tmp.c_str(), "wb");
        if (!f) throw error(fmt::format("cannot write the checkpoint '{}'", tmp));
        const bool ok = std::fwrite(head.bytes().data(), 1, head.bytes().size(), f) == head.bytes().size() &&
                        std::fwrite(body.data(), 1, body.size(), f) == body.size() && std::fflush(f) == 0;
        if (std::fclose(f) != 0 || !ok) {
            std::remove(tmp.c_str());
            throw error(fmt::format("cannot write the checkpoint '{}' (disk full?)", tmp));
        }
    }
    std::filesystem::rename(tmp, path);
    auto files = detail::checkpoint_files(directory);
    for (std::size_t k = 0; k + std::size_t(keep) < files.size(); ++k) std::filesystem::remove(files[k].second);
    return path;
}

/// Reads and checks one checkpoint of scene type `scene` (empty: any; the caller checks f.scene);
/// throws invalid_parameter naming the file and the cause (not a checkpoint, another format,
/// version or scene type, damaged body).
inline checkpoint_file read_checkpoint(const std::string& path, std::string_view scene) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw invalid_parameter(fmt::format("checkpoint '{}'", path), "cannot be read");
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string what = fmt::format("checkpoint '{}'", path);
    if (bytes.size() < 8 + checkpoint_magic.size() || bytes.compare(8, checkpoint_magic.size(), checkpoint_magic) != 0)
        throw invalid_parameter(what, "is not an mhbs checkpoint (no header)");
    archive_reader head(bytes, what);
    std::string magic, version, stored_scene;
    std::uint32_t format = 0;
    std::uint64_t sequence = 0, size = 0, checksum = 0;
    head(magic)(format);
    if (format != checkpoint_format)
        throw invalid_parameter(what, fmt::format("has format {}, this build reads format {}", format, checkpoint_format));
    head(version)(stored_scene)(sequence)(size)(checksum);
    if (version != library_version)
        throw invalid_parameter(what, fmt::format("was written by mhbs {}, this is mhbs {}", version, library_version));
    if (!scene.empty() && stored_scene != scene)
        throw invalid_parameter(what, fmt::format("is of scene type '{}', this run is '{}'", stored_scene, scene));
    const std::size_t header = head.position();
    if (bytes.size() - header != size)
        throw invalid_parameter(what, fmt::format("is truncated or padded: body of {} bytes announced, file of {} bytes",
                                                  size, bytes.size()));
    checkpoint_file f{path, sequence, stored_scene, bytes.substr(bytes.size() - size)};
    if (fnv1a64(f.body) != checksum) throw invalid_parameter(what, "is damaged: the checksum of its body does not match");
    return f;
}

/// The newest checkpoint of `directory` that reads and checks; an older one when the newest is
/// damaged. `report` receives one line per file refused and the one used.
inline checkpoint_file newest_valid_checkpoint(const std::string& directory, std::string_view scene,
                                               std::vector<std::string>& report) {
    auto files = detail::checkpoint_files(directory);
    if (files.empty()) throw invalid_parameter("--resume", fmt::format("'{}' holds no checkpoint_<n>.bin", directory));
    std::string last_error;
    for (auto it = files.rbegin(); it != files.rend(); ++it) {
        try {
            auto f = read_checkpoint(it->second.string(), scene);
            report.push_back(fmt::format("resuming from {} (checkpoint {})", f.path, f.sequence));
            return f;
        } catch (const invalid_parameter& e) {
            report.push_back(fmt::format("skipped: {}", e.what()));
            last_error = e.what();
        }
    }
    throw invalid_parameter("--resume", fmt::format("no checkpoint in '{}' can be used; the last: {}", directory, last_error));
}

}  // namespace mhbs::protocol
