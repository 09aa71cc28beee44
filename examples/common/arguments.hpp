// Command-line options for the example programs: `--name value` and `--flag`, each declared with
// a help line. Unknown options and bad numbers are errors that name the option (exit code 2).
#pragma once

#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace mhbs_examples {

class usage_error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class arguments {
public:
    struct option {
        std::string name, value_hint, help;
        bool flag;
    };

    /// `operands`: what the program takes besides options (e.g. "DIR [DIR...]"), shown in the usage
    /// line; empty: none, and a bare word is an error.
    arguments(std::string program, std::string summary, std::vector<option> options, std::string operands = "")
        : program_(std::move(program)), summary_(std::move(summary)), operands_hint_(std::move(operands)),
          options_(std::move(options)) {
        options_.push_back({"help", "", "show this help", true});
        options_.push_back({"help-markdown", "", "the options as a Markdown table (what docs/ embeds), then exit", true});
    }

    /// Parses argv; throws usage_error on anything it does not know.
    void parse(int argc, char** argv) {
        for (int k = 1; k < argc; ++k) {
            std::string a = argv[k];
            if (a.rfind("--", 0) != 0) {
                if (operands_hint_.empty()) throw usage_error(fmt::format("unexpected argument '{}'", a));
                operands_.push_back(a);
                continue;
            }
            a = a.substr(2);
            std::string value;
            bool has_value = false;
            if (auto eq = a.find('='); eq != std::string::npos) {
                value = a.substr(eq + 1);
                a = a.substr(0, eq);
                has_value = true;
            }
            const option* o = find(a);
            if (!o) throw usage_error(fmt::format("unknown option --{} (see --help)", a));
            if (o->flag) {
                values_[a] = "1";
                continue;
            }
            if (!has_value) {
                if (k + 1 >= argc) throw usage_error(fmt::format("--{} needs a value ({})", a, o->value_hint));
                value = argv[++k];
            }
            values_[a] = value;
        }
    }

    /// --help or --help-markdown: print usage() and stop.
    [[nodiscard]] bool help() const { return has("help") || has("help-markdown"); }
    /// The names of the options given, in name order.
    [[nodiscard]] std::vector<std::string> given() const {
        std::vector<std::string> names;
        for (const auto& [name, value] : values_) names.push_back(name);
        return names;
    }
    [[nodiscard]] bool has(const std::string& name) const { return values_.count(name) > 0; }
    /// The words given that are not options, in order.
    [[nodiscard]] const std::vector<std::string>& operands() const noexcept { return operands_; }

    /// The value of --name, which must be one of `allowed` (its first entry when absent).
    [[nodiscard]] std::string choice(const std::string& name, const std::vector<std::string>& allowed) const {
        const std::string v = text(name, allowed.front());
        for (const auto& a : allowed)
            if (a == v) return v;
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        throw usage_error(fmt::format("--{} must be one of {}, got '{}'", name, list, v));
    }

    [[nodiscard]] std::string text(const std::string& name, const std::string& fallback) const {
        auto it = values_.find(name);
        return it == values_.end() ? fallback : it->second;
    }

    [[nodiscard]] double number(const std::string& name, double fallback) const {
        auto it = values_.find(name);
        if (it == values_.end()) return fallback;
        char* end = nullptr;
        const double v = std::strtod(it->second.c_str(), &end);
        if (end == it->second.c_str() || *end != '\0')
            throw usage_error(fmt::format("--{} expects a number, got '{}'", name, it->second));
        return v;
    }

    [[nodiscard]] long long integer(const std::string& name, long long fallback) const {
        const double v = number(name, double(fallback));
        // The range check first: casting a double beyond long long is undefined (found by fuzzing).
        if (!(v >= -9.0e18 && v <= 9.0e18) || v != std::trunc(v))
            throw usage_error(fmt::format("--{} expects a whole number, got '{}'", name, text(name, "")));
        return (long long)v;
    }

    /// The help text, or with --help-markdown the options as a Markdown table (docs/ embeds it
    /// through scripts/docs_tables.sh, so the docs' option list cannot fall behind the program).
    [[nodiscard]] std::string usage() const {
        if (has("help-markdown")) {
            auto cell = [](std::string t) {
                std::string out;
                for (char c : t) {
                    if (c == '|') out += '\\';
                    out += c == '\n' ? ' ' : c;
                }
                return out;
            };
            std::string s = "| option | meaning |\n|---|---|\n";
            for (const auto& o : options_) s += fmt::format("| `{}` | {} |\n", cell(label(o)), cell(o.help));
            return s;
        }
        std::string s = fmt::format("{}\n\nusage: {} [options]{}\n\noptions:\n", summary_, program_,
                                    operands_hint_.empty() ? "" : " " + operands_hint_);
        for (const auto& o : options_) s += fmt::format("  {:<30} {}\n", label(o), o.help);
        return s;
    }

private:
    /// "--name" for a flag, "--name VALUE-HINT" otherwise: the left column of both helps.
    static std::string label(const option& o) {
        return o.flag ? fmt::format("--{}", o.name) : fmt::format("--{} {}", o.name, o.value_hint);
    }

    std::string program_, summary_, operands_hint_;
    std::vector<option> options_;
    std::map<std::string, std::string> values_;
    std::vector<std::string> operands_;

    const option* find(const std::string& name) const {
        for (const auto& o : options_)
            if (o.name == name) return &o;
        return nullptr;
    }
};

}  // namespace mhbs_examples
