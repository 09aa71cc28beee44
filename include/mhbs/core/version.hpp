// The library's version (the CMake project's VERSION; tests/engine/concepts_test.cpp checks they agree).
#pragma once

#include <string_view>

namespace mhbs {

inline constexpr std::string_view library_version = "0.1.0";

}  // namespace mhbs
