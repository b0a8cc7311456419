#include <doctest/doctest.h>

#include <sinkhole/analytical/drag.hpp>

#include <cmath>
#include <string>

using namespace sinkhole;
namespace drag = sinkhole::analytical::drag;
using drag::Closure;

namespace {
constexpr double d = 1.5e-3, rho = 1000.0, mu = 1e-3;
constexpr Closure all[] = {Closure::stokes, Closure::white, Closure::ergun_wen_yu, Closure::gidaspow, Closure::di_felice};
}  // namespace

TEST_CASE("stokes_drag_is_eq_2_7") {
  CHECK(drag::force(Closure::stokes, d, 0.4, 0.01, rho, mu) == doctest::Approx(3.0 * drag::pi * mu * d * 0.01));
}

TEST_CASE("white_drag_tends_to_stokes_as_re_goes_to_zero") {
  // C_d |u_r| -> 24 mu/(rho d) (E13): c / c_stokes = 1 + (6/(1 + sqrt Re) + 0.4) Re / 24.
  double prev = INFINITY;
  for (double u : {1e-2, 1e-4, 1e-6, 1e-8}) {
    const double re = rho * u * d / mu;
    const double ratio = drag::white_coefficient(d, u, rho, mu) / drag::stokes_coefficient(d, mu);
    CHECK(ratio - 1.0 == doctest::Approx((6.0 / (1.0 + std::sqrt(re)) + 0.4) * re / 24.0).epsilon(1e-6));
    CHECK(ratio - 1.0 < prev);
    prev = ratio - 1.0;
  }
  CHECK(drag::white_coefficient(d, 0.0, rho, mu) == doctest::Approx(drag::stokes_coefficient(d, mu)).epsilon(1e-15));
}

TEST_CASE("dilute_closures_tend_to_porosity_corrected_stokes_as_re_goes_to_zero") {
  // Wen–Yu (Eq. 5.5 in 5.3): c -> 3 pi mu d n^-2.7; Gidaspow: 3 pi mu d n^-2.65; both Stokes at
  // n -> 1. Di Felice with Dallavalle's C_d -> (4.8^2 / 24) 3 pi mu d n^(2 - 1 - 3.7) ... at n = 1
  // it is 0.96 Stokes (4.8^2 = 23.04 instead of 24).
  const double cs = drag::stokes_coefficient(d, mu);
  for (double n : {0.85, 0.95, 0.999999}) {
    CAPTURE(n);
    CHECK(drag::ergun_wen_yu_coefficient(d, n, 0.0, rho, mu) == doctest::Approx(cs * std::pow(n, -2.7)).epsilon(1e-12));
    CHECK(drag::gidaspow_coefficient(d, n, 0.0, rho, mu) == doctest::Approx(cs * std::pow(n, -2.65)).epsilon(1e-12));
    CHECK(drag::di_felice_coefficient(d, n, 0.0, rho, mu) ==
          doctest::Approx(cs * 23.04 / 24.0 * std::pow(n, 2.0 - 1.0 - 3.7)).epsilon(1e-12));
  }
  CHECK(drag::ergun_wen_yu_coefficient(d, 1.0 - 1e-9, 1e-9, rho, mu) == doctest::Approx(cs).epsilon(1e-6));
}

TEST_CASE("every_closure_is_finite_with_zero_force_at_zero_relative_velocity") {
  for (auto c : all) {
    for (double n : {0.3, 0.4, 0.6, 0.78, 0.79, 0.8, 0.81, 0.95}) {
      CAPTURE(drag::name(c));
      CAPTURE(n);
      const double k = drag::coefficient(c, d, n, 0.0, rho, mu);
      CHECK(std::isfinite(k));
      CHECK(k > 0.0);
      CHECK(drag::force(c, d, n, 0.0, rho, mu) == 0.0);
      CHECK(drag::force(c, d, n, -0.01, rho, mu) == doctest::Approx(-drag::force(c, d, n, 0.01, rho, mu)));
    }
  }
}

TEST_CASE("ergun_beta_of_e11_equals_gidaspow_dense_branch") {
  for (double n : {0.3, 0.4, 0.6, 0.75}) {
    for (double u : {0.0, 1e-3, 0.1, 1.0}) {
      CHECK(drag::ergun_wen_yu_coefficient(d, n, u, rho, mu) == doctest::Approx(drag::gidaspow_coefficient(d, n, u, rho, mu)).epsilon(1e-13));
    }
  }
  // Eq. 5.3 with the E11 beta, by hand, n = 0.4, u = 0.01 m/s.
  const double n = 0.4, u = 0.01;
  const double beta = 150 * mu * (1 - n) * (1 - n) / (n * n * d * d) + 1.75 * (1 - n) * rho * u / (n * d);
  CHECK(drag::force(Closure::ergun_wen_yu, d, n, u, rho, mu) ==
        doctest::Approx(n / (1 - n) * beta * drag::pi * d * d * d / 6.0 * u));
}

TEST_CASE("porosity_switch_at_0_8_is_continuous_when_blended_and_a_bounded_jump_when_sharp") {
  for (double u : {0.0, 0.01, 1.0}) {
    CAPTURE(u);
    // Blended (default): continuous across 0.8.
    const double below = drag::ergun_wen_yu_coefficient(d, 0.8 - 1e-9, u, rho, mu);
    const double above = drag::ergun_wen_yu_coefficient(d, 0.8 + 1e-9, u, rho, mu);
    CHECK(above == doctest::Approx(below).epsilon(1e-7));
    const double gb = drag::gidaspow_coefficient(d, 0.8 - 1e-9, u, rho, mu);
    const double ga = drag::gidaspow_coefficient(d, 0.8 + 1e-9, u, rho, mu);
    CHECK(ga == doctest::Approx(gb).epsilon(1e-7));
    // Outside the window the printed branches hold exactly.
    CHECK(drag::ergun_wen_yu_coefficient(d, 0.77, u, rho, mu) == drag::ergun_wen_yu_coefficient(d, 0.77, u, rho, mu, 0.0));
    CHECK(drag::ergun_wen_yu_coefficient(d, 0.83, u, rho, mu) == drag::ergun_wen_yu_coefficient(d, 0.83, u, rho, mu, 0.0));
  }
  // Sharp (w = 0): the jump at n = 0.8 is the Wen–Yu/Ergun ratio, 0.877 viscous and 0.269 inertial.
  const double n = 0.8;
  const double viscous = drag::ergun_wen_yu_coefficient(d, n, 0.0, rho, mu, 0.0) /
                         drag::ergun_wen_yu_coefficient(d, std::nextafter(n, 0.0), 0.0, rho, mu, 0.0);
  CHECK(viscous == doctest::Approx(18.0 * (1 - n) * std::pow(n, -3.7) / (150.0 * (1 - n) * (1 - n) / (n * n))).epsilon(1e-9));
  CHECK(viscous == doctest::Approx(0.877).epsilon(1e-3));
  const double big = 50.0;  // inertia-dominated (Re = 6e4)
  const double inertial = drag::ergun_wen_yu_coefficient(d, n, big, rho, mu, 0.0) /
                          drag::ergun_wen_yu_coefficient(d, std::nextafter(n, 0.0), big, rho, mu, 0.0);
  CHECK(inertial > 0.26);
  CHECK(inertial < 0.30);
}

TEST_CASE("cd_switch_at_re_1000_is_a_bounded_jump") {
  // Eq. 5.6: 24 (1 + 0.15 Re^0.687) / Re = 0.4384 at Re = 1000 against 0.43 above: a 1.9% jump;
  // Gidaspow's 0.44: 0.4%.
  const double n = 0.9;
  const double u_switch = 1000.0 * mu / (n * rho * d);
  const double lo = u_switch * (1 - 1e-12), hi = u_switch * (1 + 1e-12);
  const double jump_ewy = drag::ergun_wen_yu_coefficient(d, n, hi, rho, mu) / drag::ergun_wen_yu_coefficient(d, n, lo, rho, mu);
  const double jump_gid = drag::gidaspow_coefficient(d, n, hi, rho, mu) / drag::gidaspow_coefficient(d, n, lo, rho, mu);
  const double cd_low = 24.0 * (1 + 0.15 * std::pow(1000.0, 0.687)) / 1000.0;
  CHECK(jump_ewy == doctest::Approx(0.43 / cd_low).epsilon(1e-9));
  CHECK(std::abs(1.0 - jump_ewy) < 0.02);
  CHECK(std::abs(1.0 - jump_gid) < 0.005);
}

TEST_CASE("drag_force_grows_with_relative_speed_and_falls_with_porosity") {
  for (auto c : all) {
    CAPTURE(drag::name(c));
    double prev = 0.0;
    for (double u = 1e-4; u < 1.0; u *= 2.0) {
      const double f = drag::force(c, d, 0.4, u, rho, mu);
      CHECK(f > prev);
      prev = f;
    }
    if (c != Closure::stokes && c != Closure::white) {
      CHECK(drag::coefficient(c, d, 0.35, 0.01, rho, mu) > drag::coefficient(c, d, 0.45, 0.01, rho, mu));
    }
  }
}

TEST_CASE("template_and_runtime_closure_choice_agree") {
  CHECK(drag::coefficient<Closure::gidaspow>(d, 0.4, 0.02, rho, mu) == drag::coefficient(Closure::gidaspow, d, 0.4, 0.02, rho, mu));
  CHECK(drag::coefficient<Closure::di_felice>(d, 0.4, 0.02, rho, mu) == drag::coefficient(Closure::di_felice, d, 0.4, 0.02, rho, mu));
}

TEST_CASE("checked_drag_force_rejects_bad_input") {
  auto msg = [](auto f) {
    try {
      f();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(msg([] { drag::checked_force(Closure::gidaspow, d, 1.0, 0.01); }).find("porosity") != std::string::npos);
  CHECK(msg([] { drag::checked_force(Closure::gidaspow, -d, 0.4, 0.01); }).find("diameter") != std::string::npos);
  CHECK(msg([] { drag::checked_force(Closure::white, d, 0.4, 1e3); }).find("2e5") != std::string::npos);
  CHECK(msg([] { drag::checked_force(Closure::stokes, d, 0.4, NAN); }).find("finite") != std::string::npos);
}
