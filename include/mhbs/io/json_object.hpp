// A flat JSON object writer for summaries: numbers, strings, booleans, nested objects as text.
// Written atomically (temporary file, then rename) so a reader never sees half a file.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "mhbs/core/error.hpp"

namespace mhbs::io {

class json_object {
public:
    json_object& number(const std::string& key, double v) {
        return raw(key, std::isfinite(v) ? fmt::format("{:.17g}", v) : std::string("null"));
    }
    json_object& integer(const std::string& key, long long v) { return raw(key, fmt::format("{}", v)); }
    json_object& boolean(const std::string& key, bool v) { return raw(key, v ? "true" : "false"); }
    json_object& string(const std::string& key, const std::string& v) { return raw(key, quote(v)); }
    json_object& object(const std::string& key, const json_object& v) { return raw(key, v.text(1)); }
    json_object& numbers(const std::string& key, const std::vector<double>& v) {
        std::string s = "[";
        for (std::size_t k = 0; k < v.size(); ++k)
            s += fmt::format("{}{}", k ? ", " : "", std::isfinite(v[k]) ? fmt::format("{:.17g}", v[k]) : "null");
        return raw(key, s + "]");
    }

    [[nodiscard]] std::string text(int indent = 0) const {
        const std::string pad(std::size_t(2 * (indent + 1)), ' '), end(std::size_t(2 * indent), ' ');
        std::string s = "{\n";
        for (std::size_t k = 0; k < fields_.size(); ++k)
            s += fmt::format("{}{}: {}{}\n", pad, quote(fields_[k].first), fields_[k].second,
                             k + 1 < fields_.size() ? "," : "");
        return s + end + "}";
    }

    void save(const std::string& path) const {
        const std::string tmp = path + ".tmp";
        std::FILE* f = std::fopen(tmp.c_str(), "w");
        if (!f) throw invalid_parameter("output file", fmt::format("cannot write '{}'", tmp));
        const std::string t = text() + "\n";
        std::fputs(t.c_str(), f);
        std::fclose(f);
        std::rename(tmp.c_str(), path.c_str());
    }

private:
    std::vector<std::pair<std::string, std::string>> fields_;

    json_object& raw(const std::string& key, std::string v) {
        fields_.emplace_back(key, std::move(v));
        return *this;
    }
    static std::string quote(const std::string& s) {
        std::string q = "\"";
        for (char c : s) {
            if (c == '"' || c == '\\') q += '\\';
            if (c == '\n') {
                q += "\\n";
                continue;
            }
            q += c;
        }
        return q + "\"";
    }
};

}  // namespace mhbs::io
