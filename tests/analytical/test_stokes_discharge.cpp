#include <doctest/doctest.h>

#include <sinkhole/analytical/stokes_discharge.hpp>
#include <sinkhole/core/constants.hpp>

#include <cmath>
#include <string>

using namespace sinkhole;
using namespace sinkhole::analytical;
namespace u = sinkhole::units;

namespace {
u::length mm_(double v) { return u::length::from_value(v * 1e-3); }
u::velocity mps(double v) { return u::velocity::from_value(v); }
std::string stokes_error(auto f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}
StokesDischargeParams medium_sand() {
  StokesDischargeParams p;
  p.grain_diameter = mm_(0.97);
  p.opening_width = mm_(3.0);
  p.porosity = 0.4;
  p.arch_height = mm_(1.0);
  return p;
}
}  // namespace

TEST_CASE("exact_fall_time_solves_eq_7_6_for_every_P") {
  // k_s s0 / v_f = tau - (1 - exp(-tau)) (Eq. 7.6 integrated), tau = k_s t0 (ERRATA E20).
  for (double P : {1e-14, 1e-10, 1e-6, 1e-3, 0.05, 0.2, 1.0, 3.0, 30.0, 1e3, 1e6}) {
    const double tau = stokes_fall_time_exact(P);
    CAPTURE(P);
    CHECK(tau - (-std::expm1(-tau)) == doctest::Approx(P).epsilon(1e-12));
  }
}

TEST_CASE("taylor_fall_time_is_the_small_P_limit_of_the_exact_one") {
  // tau = sqrt(2P) (1 + sqrt(2P)/6 + ...): the Taylor form (Eq. 7.11) is exact as P -> 0 and its
  // relative error falls like sqrt(P).
  double prev = 1.0;
  for (double P : {1e-2, 1e-4, 1e-6, 1e-8}) {
    const double err = 1.0 - stokes_fall_time_taylor(P) / stokes_fall_time_exact(P);
    CAPTURE(P);
    CHECK(err > 0.0);  // Taylor is short
    CHECK(err == doctest::Approx(std::sqrt(2.0 * P) / 6.0).epsilon(0.1));
    CHECK(err < prev / 9.0);
    prev = err;
  }
}

TEST_CASE("taylor_error_matches_errata_e21") {
  // t0: > 10% short for P >= 0.2 and growing without limit towards -100% (sqrt(2P)/(P+1) -> 0).
  for (double P : {0.2, 1.0, 10.0, 1e3}) {
    CHECK(stokes_fall_time_taylor(P) / stokes_fall_time_exact(P) < 0.9);
  }
  CHECK(stokes_fall_time_taylor(1e6) / stokes_fall_time_exact(1e6) < 0.01);
  // v_s0 = v_f (1 - exp(-tau)): the Taylor value is short by at most about 10% (at P ~ 1).
  double worst = 0.0, worst_P = 0.0;
  for (double P = 1e-6; P < 1e4; P *= 1.05) {
    const double e = 1.0 - std::expm1(-stokes_fall_time_taylor(P)) / std::expm1(-stokes_fall_time_exact(P));
    if (e > worst) worst = e, worst_P = P;
  }
  CHECK(worst > 0.08);
  CHECK(worst < 0.12);
  CHECK(worst_P > 0.3);
  CHECK(worst_P < 3.0);
}

TEST_CASE("stokes_discharge_matches_eqs_7_11_to_7_16") {
  const auto p = medium_sand();
  const auto vf = mps(0.05);
  const auto r = stokes_discharge(p, vf);
  const double d = 0.97e-3, rho = 2650.0, mu = 1e-3, s0 = 1e-3, D = 3e-3, n = 0.4;
  const double m = constants::pi * d * d * d * rho / 6.0;
  // Eq. 7.11 as printed, with the grain mass.
  CHECK(r.t0_taylor.value() == doctest::Approx(std::sqrt(2.0 * m * s0 / (3.0 * constants::pi * mu * d * 0.05))));
  const double ks = 3.0 * constants::pi * mu * d / m;
  CHECK(r.relaxation_rate.value() == doctest::Approx(ks));
  CHECK(r.P == doctest::Approx(ks * s0 / 0.05));
  // Eq. 7.6: the grain covers s0 in t0_exact.
  const double t0 = r.t0_exact.value();
  CHECK(0.05 * (t0 - (1.0 - std::exp(-ks * t0)) / ks) == doctest::Approx(s0).epsilon(1e-12));
  CHECK(r.sand_velocity.value() == doctest::Approx(0.05 * (1.0 - std::exp(-ks * t0))));
  CHECK(r.sand_velocity_taylor.value() == doctest::Approx(0.05 * (1.0 - std::exp(-ks * r.t0_taylor.value()))));
  CHECK(r.water_flow.value() == doctest::Approx(0.05 * D * n));                          // Eq. 7.15
  CHECK(r.sand_flow.value() == doctest::Approx(r.sand_velocity.value() * D * (1.0 - n)));  // Eq. 7.16
}

TEST_CASE("stokes_discharge_is_finite_as_P_goes_to_zero_and_to_infinity") {
  auto p = medium_sand();
  p.arch_height = mm_(0.0);  // P = 0
  auto r0 = stokes_discharge(p, mps(0.05));
  CHECK(r0.t0_exact.value() == 0.0);
  CHECK(r0.t0_taylor.value() == 0.0);
  CHECK(r0.sand_velocity.value() == 0.0);
  CHECK(std::isfinite(r0.water_flow.value()));
  // Tiny grains: k_s huge, P ~ 1e8: the grain moves with the water, t0 -> s0/v_f + 1/k_s.
  p.arch_height = mm_(1.0);
  p.grain_diameter = mm_(1e-4);
  auto r1 = stokes_discharge(p, mps(0.05));
  CHECK(r1.P > 1e6);
  CHECK(r1.t0_exact.value() == doctest::Approx(1e-3 / 0.05 + 1.0 / r1.relaxation_rate.value()).epsilon(1e-12));
  CHECK(r1.sand_velocity.value() == doctest::Approx(0.05).epsilon(1e-12));
  CHECK(std::isfinite(r1.sand_flow.value()));
  CHECK(stokes_fall_time_exact(1e300) == doctest::Approx(1e300));
}

TEST_CASE("stokes_discharge_domain_errors_name_the_condition") {
  auto p = medium_sand();
  CHECK(stokes_error([&] { stokes_discharge(p, mps(0.0)); }).find("v_f0 must be > 0") != std::string::npos);
  p.porosity = 1.2;
  CHECK(stokes_error([&] { stokes_discharge(p, mps(0.05)); }).find("porosity") != std::string::npos);
  p = medium_sand();
  p.arch_height = mm_(-1.0);
  CHECK(stokes_error([&] { stokes_discharge(p, mps(0.05)); }).find("s0 must be >= 0") != std::string::npos);
  CHECK_THROWS_AS(stokes_fall_time_exact(-1.0), Error);
}
