// Stability: the unit-string parser (core/unit_string.hpp) on extreme and malformed text.
// Every input gives a finite SI value or a sinkhole::Error that quotes the text; never a crash,
// a read past the end, an integer overflow or a NaN/inf (cases found by tests/fuzz included).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include <sinkhole/core/unit_string.hpp>

namespace ut = sinkhole::units_text;
using sinkhole::Error;

namespace {
/// "" when `text` parses to a finite value, else the error message.
std::string outcome(const std::string& text) {
  try {
    ut::Parsed p = ut::parse(text);
    REQUIRE(std::isfinite(p.si_value));
    return {};
  } catch (const Error& e) {
    return e.what();
  }
}
}  // namespace

TEST_CASE("unit_string_refuses_non_finite_and_out_of_range_numbers") {
  for (const char* text : {"nan m", "inf m", "-inf s", "1e400 m", "-1e400 m", "1e308 km", "1e308 km^2",
                           "1e300 mm^-64"}) {
    INFO(std::string(text));
    std::string msg = outcome(text);
    CHECK(!msg.empty());
    CHECK(msg.find(text) != std::string::npos);
  }
  // Small but representable values are kept, not flushed to an error.
  CHECK(ut::parse_si("1e-300 m", ut::length_dim) == doctest::Approx(1e-300));
  CHECK(ut::parse_si("-0 m", ut::length_dim) == 0.0);
  CHECK(ut::parse_si("1.7976931348623157e308 m", ut::length_dim) > 1e308);
}

TEST_CASE("unit_string_trailing_operators_are_refused_without_reading_past_the_end") {
  // "3 m/s(m/s)^" read one byte past the buffer before the fix (found by tests/fuzz).
  for (const char* text : {"1 m^", "3 m/s(m/s)^", "1 m^+", "1 m^-", "1 m/", "1 m*", "1 (m", "1 m)", "1 ^2", "1 ()"}) {
    INFO(std::string(text));
    CHECK(!outcome(text).empty());
  }
}

TEST_CASE("unit_string_huge_exponents_are_refused_without_integer_overflow") {
  // Exponents that overflowed int in Dimension::pow / operator* before the fix (tests/fuzz).
  CHECK(outcome("1 m^2147483647").find("out of range") != std::string::npos);
  CHECK(outcome("1 (m^64)^64").find("out of range") != std::string::npos);
  CHECK(outcome("1 m^99999999999999999999").find("exponent") != std::string::npos);
  std::string many = "1";
  for (int i = 0; i < 200; ++i) many += " m";
  CHECK(outcome(many).find("out of range") != std::string::npos);
  CHECK(ut::parse_si("1 mm^64 mm^-63", ut::length_dim) == doctest::Approx(1e-3));
}

TEST_CASE("unit_string_deep_parentheses_are_refused_without_stack_overflow") {
  // A million nested parentheses overflowed the stack (segfault) before the depth limit.
  std::string deep = "1 " + std::string(1000000, '(') + "m" + std::string(1000000, ')');
  CHECK(outcome(deep).find("nested") != std::string::npos);
  CHECK(ut::parse_si("1 ((((m))))", ut::length_dim) == 1.0);
}

TEST_CASE("unit_string_empty_blank_and_binary_text_is_refused") {
  CHECK(outcome("").find("number is missing") != std::string::npos);
  CHECK(outcome("   ").find("number is missing") != std::string::npos);
  CHECK(!outcome(std::string("1 m\0m", 5)).empty());
  CHECK(!outcome("\xff\xfe\x01 m").empty());
  CHECK(!outcome("1 \xff\xfe").empty());
}

TEST_CASE("unit_string_wrong_dimension_names_expected_and_found") {
  CHECK_THROWS_WITH_AS(ut::parse_si("3 m/s", ut::length_dim),
                       doctest::Contains("expected a length (m) but got a velocity"), Error);
  CHECK_THROWS_WITH_AS(ut::parse_si("3", ut::length_dim), doctest::Contains("dimensionless"), Error);
}
