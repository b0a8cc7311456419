#include <doctest/doctest.h>

#include <sinkhole/analytical/permeability.hpp>

#include "helpers.hpp"

#include <string>

using namespace sinkhole;
using namespace sinkhole::analytical;
namespace u = sinkhole::units;
using namespace analytical_test;

TEST_CASE("kozeny_carman_matches_eq_3_4_values_within_5_percent") {
  // Eq. 3.4: 2.2e-2 (coarse, 1.52 mm), 9.1e-3 (medium, 0.96 mm), 2.8e-4 m/s (fine, 0.17 mm) at
  // n = 0.4. ERRATA E4: neither gamma_w reproduces all three to 2 digits; both are within 5%.
  const double d[] = {1.52, 0.96, 0.17};
  const double printed[] = {2.2e-2, 9.1e-3, 2.8e-4};
  const auto gamma_10kN = u::unit_weight::from_value(1.0e4);
  for (int i = 0; i < 3; ++i) {
    CAPTURE(d[i]);
    CHECK(kozeny_carman(mm(d[i]), 0.4, gamma_10kN).value() == doctest::Approx(printed[i]).epsilon(0.05));
    CHECK(kozeny_carman(mm(d[i]), 0.4).value() == doctest::Approx(printed[i]).epsilon(0.05));
  }
  // The medium sand with 10 kN/m^3 is the value the text prints to two digits.
  CHECK(kozeny_carman(mm(0.96), 0.4, gamma_10kN).value() == doctest::Approx(9.1e-3).epsilon(0.005));
}

TEST_CASE("kozeny_carman_equals_eq_7_14_closed_form") {
  // Eq. 7.14: k = rho g d^2 n^3 / (180 mu (1-n)^2) -- the same law as Eq. 3.4 with C_s = 2.5,
  // S_s = 6/d, T^2 = 2, gamma_w = rho g.
  for (double n : {0.3, 0.38, 0.4, 0.45}) {
    for (double d : {0.17e-3, 0.96e-3, 1.5e-3}) {
      const double closed = 1000.0 * 9.81 * d * d * n * n * n / (180.0 * 1e-3 * (1 - n) * (1 - n));
      CHECK(kozeny_carman(u::length::from_value(d), n).value() == doctest::Approx(closed).epsilon(1e-12));
    }
  }
}

TEST_CASE("kozeny_carman_grows_with_grain_size_squared_and_with_porosity") {
  const double k1 = kozeny_carman(mm(1.0), 0.4).value();
  CHECK(kozeny_carman(mm(2.0), 0.4).value() == doctest::Approx(4.0 * k1));
  double previous = 0.0;
  for (double n = 0.25; n < 0.6; n += 0.05) {
    const double k = kozeny_carman(mm(1.0), n).value();
    CHECK(k > previous);
    previous = k;
  }
}

TEST_CASE("porosity_scaling_reproduces_kozeny_carman_from_a_reference_state") {
  // Sec. 5.2.3: k = k0 f(e)/f(e0), f(e) = e^3/(1+e). Starting from Kozeny–Carman at n0 it must
  // land on Kozeny–Carman at n (same law), and be the identity at n = n0.
  const auto k0 = kozeny_carman(mm(1.5), 0.4);
  CHECK(permeability_at_porosity(k0, 0.4, 0.4).value() == doctest::Approx(k0.value()));
  for (double n : {0.35, 0.45, 0.6, 0.8}) {
    CHECK(permeability_at_porosity(k0, 0.4, n).value() == doctest::Approx(kozeny_carman(mm(1.5), n).value()));
  }
  // Ch. 5's calibrated k0 = 0.025 m/s at n = 0.4 rises in a loosened zone.
  const auto k_cal = u::hydraulic_conductivity::from_value(0.025);
  CHECK(permeability_at_porosity(k_cal, 0.4, 0.5).value() > 0.025);
  CHECK(kozeny_carman_void_function(void_ratio(0.5)) == doctest::Approx(0.5));  // e = 1: 1/2
}

TEST_CASE("kozeny_carman_rejects_inputs_outside_its_domain") {
  CHECK(error_of([] { (void)kozeny_carman(mm(1.0), 1.0); }).find("porosity n must be in (0, 1)") != std::string::npos);
  CHECK(error_of([] { (void)kozeny_carman(mm(1.0), 0.0); }).find("porosity") != std::string::npos);
  CHECK(error_of([] { (void)kozeny_carman(mm(0.0), 0.4); }).find("grain diameter d_p must be > 0") != std::string::npos);
  CHECK(error_of([] { (void)kozeny_carman(mm(1.0), 0.4, u::unit_weight::from_value(-1.0)); }).find("gamma_w") !=
        std::string::npos);
}
