// An append-only CSV log that flushes every row, so a crash or a kill loses nothing written.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "mhbs/core/error.hpp"

namespace mhbs::io {

class csv_log {
public:
    csv_log(const std::string& path, const std::vector<std::string>& columns) : columns_(columns.size()) {
        file_ = std::fopen(path.c_str(), "w");
        if (!file_) throw invalid_parameter("output file", fmt::format("cannot write '{}'", path));
        for (std::size_t k = 0; k < columns.size(); ++k) fmt::print(file_, "{}{}", k ? "," : "", columns[k]);
        fmt::print(file_, "\n");
        std::fflush(file_);
    }
    csv_log(const csv_log&) = delete;
    csv_log& operator=(const csv_log&) = delete;
    ~csv_log() {
        if (file_) std::fclose(file_);
    }

    /// One row; values printed with 17 significant digits (exact round trip).
    void row(const std::vector<double>& values) {
        std::string line;
        for (std::size_t k = 0; k < values.size(); ++k) {
            if (k) line += ',';
            line += fmt::format("{:.17g}", values[k]);
        }
        line += '\n';
        std::fputs(line.c_str(), file_);
        std::fflush(file_);
    }

    [[nodiscard]] std::size_t columns() const noexcept { return columns_; }

private:
    std::FILE* file_ = nullptr;
    std::size_t columns_;
};

}  // namespace mhbs::io
