// warn_once (mhbs/core/warning.hpp), tested here because the hydrate properties are its first user.
#include <string>
#include <string_view>
#include <vector>

#include <catch2/catch.hpp>

#include "mhbs/core/warning.hpp"

TEST_CASE("warn_once emits each key once and restores the sink", "[hydrate][warning]") {
    std::vector<std::string> seen;
    {
        mhbs::scoped_warning_sink capture{[&](std::string_view m) { seen.emplace_back(m); }};
        CHECK(mhbs::warn_once("test.a", "first"));
        CHECK_FALSE(mhbs::warn_once("test.a", "again"));
        CHECK(mhbs::warn_once("test.b", "other key"));
        mhbs::reset_warnings();
        CHECK(mhbs::warn_once("test.a", "after reset"));
    }
    CHECK(seen == std::vector<std::string>{"first", "other key", "after reset"});
    // The guard restored the previous sink: nothing more reaches the vector.
    mhbs::scoped_warning_sink quiet{[](std::string_view) {}};
    CHECK(mhbs::warn_once("test.c", "elsewhere"));
    CHECK(seen.size() == 3);
    mhbs::reset_warnings();
}
