#include <doctest/doctest.h>

#include <sinkhole/core/units.hpp>

using namespace sinkhole;
namespace u = sinkhole::units;

TEST_CASE("unit_strings_from_the_thesis_parse_to_si") {
  CHECK(u::parse<u::length>("0.96 mm").value() == doctest::Approx(0.96e-3));
  CHECK(u::parse<u::length>("0.96mm").value() == doctest::Approx(0.96e-3));
  CHECK(u::parse<u::hydraulic_conductivity>("9.1e-3 m/s").value() == doctest::Approx(9.1e-3));
  CHECK(u::parse<u::angle>("36 deg").value() == doctest::Approx(36.0 * 3.14159265358979 / 180));
  CHECK(u::parse<u::density>("2650 kg/m^3").value() == doctest::Approx(2650));
  CHECK(u::parse<u::dynamic_viscosity>("1e-3 Pa s").value() == doctest::Approx(1e-3));
  CHECK(u::parse<u::unit_weight>("10 kN/m^3").value() == doctest::Approx(1e4));
  CHECK(u::parse<u::volumetric_flow>("60 ml/s").value() == doctest::Approx(60e-6));
  CHECK(u::parse<u::flow_per_width>("3000 ml/(s m)").value() == doctest::Approx(3e-3));
  CHECK(u::parse<u::acceleration>("9.81 m/s^2").value() == doctest::Approx(9.81));
  CHECK(u::parse<u::compressibility>("4.4e-10 1/Pa").value() == doctest::Approx(4.4e-10));
  CHECK(u::parse<u::stiffness>("1e8 N/m").value() == doctest::Approx(1e8));
  CHECK(u::parse<u::velocity>("3 m s^-1").value() == doctest::Approx(3));
  CHECK(u::parse<u::dimensionless>("0.4").value() == doctest::Approx(0.4));
}

TEST_CASE("unit_string_errors_name_the_text_and_the_problem") {
  auto message = [](auto f) {
    try { f(); } catch (const Error& e) { return std::string(e.what()); }
    return std::string("no error");
  };
  auto wrong_dim = message([] { (void)u::parse<u::velocity>("0.96 mm"); });
  CHECK(wrong_dim.find("'0.96 mm'") != std::string::npos);
  CHECK(wrong_dim.find("expected a velocity") != std::string::npos);
  CHECK(wrong_dim.find("got a length") != std::string::npos);
  CHECK(message([] { (void)u::parse<u::length>("3 furlongs"); }).find("unknown unit 'furlongs'") !=
        std::string::npos);
  CHECK(message([] { (void)u::parse<u::length>("mm"); }).find("a number is missing") != std::string::npos);
  CHECK(message([] { (void)u::parse<u::length>(""); }).find("a number is missing") != std::string::npos);
  CHECK(message([] { (void)u::parse<u::length>("1e999 m"); }).find("out of range") != std::string::npos);
  CHECK(message([] { (void)u::parse<u::flow_per_width>("3 ml/(s m"); }).find("missing ')'") !=
        std::string::npos);
  CHECK(message([] { (void)u::parse<u::length>("3 m^"); }).find("exponent") != std::string::npos);
}

TEST_CASE("dimension_of_matches_boost_units") {
  using units_text::Dimension;
  CHECK(u::dimension_of<u::velocity> == Dimension{{1, 0, -1, 0}});
  CHECK(u::dimension_of<u::unit_weight> == Dimension{{-2, 1, -2, 0}});
  CHECK(u::dimension_of<u::angle> == Dimension{{0, 0, 0, 1}});
}
