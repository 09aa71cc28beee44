// The error convention every mhbs program shares: a usage error or an invalid parameter prints
// "<program>: <message>" and exits with 2 (nothing was run); any other failure prints the same way
// and exits with 1. A program's main is then the recipe alone: return run_main("name", [&] { ... });
#pragma once

#include <cstdio>
#include <exception>
#include <string_view>

#include <fmt/format.h>

#include "arguments.hpp"
#include "mhbs/core/error.hpp"

namespace mhbs_examples {

inline constexpr int exit_usage = 2;  // bad options or parameters, refused before any work
inline constexpr int exit_failed = 1;  // a run that started and stopped

/// usage_hint: a line printed after a usage error (e.g. where the help is).
template <class Body>
int run_main(std::string_view program, Body&& body, std::string_view usage_hint = {}) noexcept {
    try {
        return body();
    } catch (const usage_error& e) {
        fmt::print(stderr, "{}: {}\n", program, e.what());
        if (!usage_hint.empty()) fmt::print(stderr, "{}\n", usage_hint);
        return exit_usage;
    } catch (const mhbs::invalid_parameter& e) {
        fmt::print(stderr, "{}: {}\n", program, e.what());
        return exit_usage;
    } catch (const std::exception& e) {
        fmt::print(stderr, "{}: {}\n", program, e.what());
        return exit_failed;
    } catch (...) {
        fmt::print(stderr, "{}: stopped by an unknown error\n", program);
        return exit_failed;
    }
}

}  // namespace mhbs_examples
