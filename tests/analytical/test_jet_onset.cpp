#include <doctest/doctest.h>

#include <sinkhole/analytical/jet_onset.hpp>

#include <cmath>
#include <string>

using namespace sinkhole;
using namespace sinkhole::analytical;
namespace u = sinkhole::units;

namespace {
JetOnsetParams base_case(double d_in_mm = 0.62) {
  // Table 8.1 base case (2D, Alsaydalani and Clayton 2014), theta = 64 deg, phi_s = 0.52.
  JetOnsetParams p;
  p.grain_diameter = u::length::from_value(0.9e-3);
  p.inlet_width = u::length::from_value(d_in_mm * 1e-3);
  p.bed_height = u::length::from_value(0.3);
  p.porosity = 0.35;
  p.friction_angle = 35.0 * u::deg;
  return p;
}
}  // namespace

TEST_CASE("jet_closed_form_equals_direct_quadrature_of_eqs_8_2_to_8_8") {
  const auto p = base_case();
  for (double lambda : {0.0, 0.3, 0.7, 0.95}) {
    CAPTURE(lambda);
    const double closed = jet_velocity_closed_form(p, lambda).value();
    CHECK(jet_velocity_quadrature(p, lambda, 1024).value() == doctest::Approx(closed).epsilon(1e-9));
    // and the quadrature converges towards it as points are added
    const double e16 = std::abs(jet_velocity_quadrature(p, lambda, 16).value() - closed);
    const double e128 = std::abs(jet_velocity_quadrature(p, lambda, 128).value() - closed);
    CHECK(e128 <= e16 + 1e-14);
  }
}

TEST_CASE("jet_closed_form_matches_errata_e24_coefficients_at_lambda_0") {
  // Independent evaluation of A', B', C (E24) at lambda = 0.
  const double rf = 1000, rs = 2650, g = 9.81, n = 0.35, d = 0.9e-3, din = 0.62e-3, H0 = 0.3, mu = 1e-3;
  const double th = 64.0 * constants::pi / 180.0, phi = 35.0 * constants::pi / 180.0, phis = 0.52;
  const double cot = 1.0 / std::tan(th), K0 = 1.0 - std::sin(phi);
  const double A = 1.75 * rf * din * din * std::log((din + 2 * H0 * cot) / din) / (2 * phis * d * n * cot);
  const double B = 150 * mu * (1 - n) * din * H0 / ((phis * d) * (phis * d) * n);
  const double C = (rs - rf) * g * (1 - n) * H0 * (din + H0 * cot) +
                   0.5 * (1 + K0 + std::cos(2 * th) - K0 * std::cos(2 * th)) * (rs - rf) * g * (1 - n) * H0 * H0 *
                       (std::tan(phi) - cot);
  const double V = (-B + std::sqrt(B * B + 4 * A * C)) / (2 * A);
  CHECK(jet_velocity_closed_form(base_case(), 0.0).value() == doctest::Approx(V).epsilon(1e-12));
}

TEST_CASE("jet_critical_velocity_is_about_2_m_per_s_for_the_base_case_errata_e26") {
  // The consistent model gives ~2.0 m/s; the experiment measured 3.22 m/s (the gap is reported
  // in docs/validation.md, not tuned away).
  const auto r = jet_onset(base_case());
  CHECK(r.critical_velocity.value() > 1.9);
  CHECK(r.critical_velocity.value() < 2.1);
  CHECK(r.critical_velocity.value() < 0.7 * 3.22);
  CHECK(r.lambda_c == 0.0);  // the minimum sits at the orifice (E25)
  CHECK(r.reynolds == doctest::Approx(1000.0 * r.critical_velocity.value() * 0.62e-3 / 1e-3));     // Eq. 8.10
  CHECK(r.froude == doctest::Approx(r.critical_velocity.value() / std::sqrt(0.9e-3 * 9.81 * 1.65)));  // Eq. 8.11
}

TEST_CASE("jet_velocity_rises_with_lambda_and_has_a_finite_limit_at_lambda_1") {
  const auto p = base_case();
  double prev = 0.0;
  for (double lambda = 0.0; lambda <= 1.0; lambda += 0.05) {
    const double v = jet_velocity_closed_form(p, std::min(lambda, 1.0)).value();
    CHECK(v > prev);
    prev = v;
  }
  const double v1 = jet_velocity_closed_form(p, 1.0).value();
  CHECK(std::isfinite(v1));
  CHECK(jet_velocity_closed_form(p, 1.0 - 1e-7).value() == doctest::Approx(v1).epsilon(1e-6));
  CHECK(v1 > 3.5);  // E25: about 1.99 -> 3.66 m/s
  CHECK(v1 < 3.8);
  CHECK_THROWS_AS(jet_velocity_quadrature(p, 1.0, 64), Error);  // quadrature needs a wedge of length > 0
}

TEST_CASE("jet_critical_velocity_falls_as_the_inlet_widens") {
  double prev = 1e9;
  for (double din : {0.2, 0.33, 0.5, 0.62, 0.8, 0.92, 1.5, 3.0}) {
    const double v = jet_onset(base_case(din)).critical_velocity.value();
    CAPTURE(din);
    CHECK(v < prev);
    prev = v;
  }
  // Figure 8.15(b): a lower friction angle lowers the critical velocity.
  auto lo = base_case(), hi = base_case();
  lo.friction_angle = 25.0 * u::deg;
  hi.friction_angle = 45.0 * u::deg;
  CHECK(jet_onset(lo).critical_velocity.value() < jet_onset(hi).critical_velocity.value());
}

TEST_CASE("jet_onset_domain_errors_name_the_condition") {
  auto p = base_case();
  p.grain_density = 900.0 * u::kg_per_m3;
  std::string msg;
  try {
    jet_onset(p);
  } catch (const Error& e) {
    msg = e.what();
  }
  CHECK(msg.find("grain density must exceed") != std::string::npos);
  CHECK_THROWS_AS(jet_velocity_closed_form(base_case(), 1.5), Error);
  p = base_case();
  p.sphericity = 0.0;
  CHECK_THROWS_AS(jet_onset(p), Error);
}
