// CHECK_INVALID(expr, text): expr throws mhbs::invalid_parameter and what() contains text.
#pragma once

#include <string>

#include <catch2/catch.hpp>

#include "mhbs/core/error.hpp"

namespace mhbs_test {

class what_contains : public Catch::MatcherBase<mhbs::invalid_parameter> {
public:
    explicit what_contains(const std::string& text) : contains_(Catch::Matchers::Contains(text)) {}
    bool match(const mhbs::invalid_parameter& e) const override { return contains_.match(e.what()); }
    std::string describe() const override { return "what() " + contains_.describe(); }

private:
    Catch::Matchers::StdString::ContainsMatcher contains_;
};

}  // namespace mhbs_test

#define CHECK_INVALID(expr, text) \
    CHECK_THROWS_MATCHES(expr, mhbs::invalid_parameter, mhbs_test::what_contains(text))
