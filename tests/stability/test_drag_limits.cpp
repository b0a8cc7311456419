// Stability cases 7 and 8 (issue 8): drag closures (analytical/drag.hpp) at zero relative
// velocity (the Stokes limit, ERRATA E13) and across their switches (Ergun/Wen–Yu at n = 0.8,
// C_d at Re = 1000), plus porosities near 0 and 1 (the drag half of case 6).
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include <sinkhole/analytical/drag.hpp>

using namespace sinkhole::analytical::drag;

namespace {
constexpr Closure all_closures[] = {Closure::stokes, Closure::white, Closure::ergun_wen_yu, Closure::gidaspow,
                                    Closure::di_felice};
constexpr double rho = 1000.0, mu = 1e-3;
constexpr double diameters[] = {1e-4, 1.5e-3, 5e-3};  // 0.1 mm .. 5 mm (the 50:1 packing)
constexpr double porosities[] = {1e-6, 0.05, 0.3, 0.4, 0.79, 0.8, 0.81, 0.95, 1.0 - 1e-9};
}  // namespace

TEST_CASE("drag_at_zero_relative_velocity_is_finite_and_zero_force_in_every_closure") {
  for (Closure c : all_closures)
    for (double d : diameters)
      for (double n : porosities) {
        INFO(name(c), " d = ", d, " n = ", n);
        const double c0 = coefficient(c, d, n, 0.0, rho, mu);
        REQUIRE(std::isfinite(c0));
        CHECK(c0 > 0.0);
        CHECK(force(c, d, n, 0.0, rho, mu) == 0.0);
        CHECK(!std::signbit(force(c, d, n, 0.0, rho, mu)));
        // Denormal and tiny speeds: finite, and the coefficient tends to its u_r = 0 value.
        for (double u : {std::numeric_limits<double>::denorm_min(), 1e-300, 1e-12}) {
          const double cu = coefficient(c, d, n, u, rho, mu);
          REQUIRE(std::isfinite(cu));
          CHECK(cu == doctest::Approx(c0).epsilon(1e-4));
          CHECK(force(c, d, n, -u, rho, mu) == doctest::Approx(-cu * u));
        }
      }
}

TEST_CASE("drag_single_grain_closures_reduce_to_stokes_at_zero_velocity") {
  for (double d : diameters) {
    const double stokes = 3.0 * pi * mu * d;  // Eq. 2.7
    CHECK(coefficient(Closure::white, d, 0.4, 0.0, rho, mu) == doctest::Approx(stokes));
    // Ergun's viscous term as Eq. 5.3 x E11: n/(1-n) 150 mu (1-n)^2/(n^2 d^2) V_p.
    const double n = 0.4;
    CHECK(coefficient(Closure::ergun_wen_yu, d, n, 0.0, rho, mu) ==
          doctest::Approx(n / (1 - n) * 150.0 * mu * (1 - n) * (1 - n) / (n * n * d * d) * grain_volume(d)));
  }
}

TEST_CASE("drag_is_finite_and_positive_over_the_whole_speed_range") {
  for (Closure c : all_closures)
    for (double d : diameters)
      for (double n : porosities)
        for (double u = 1e-15; u < 1e3; u *= 3.7) {
          const double f = force(c, d, n, u, rho, mu);
          INFO(name(c), " d = ", d, " n = ", n, " u = ", u);
          REQUIRE(std::isfinite(f));
          CHECK(f > 0.0);
        }
}

TEST_CASE("drag_checked_entry_refuses_porosity_0_and_1_and_non_finite_velocity") {
  // The hot-loop closures are undefined at n = 0 and n = 1 exactly (n/(1-n)); the coupling
  // clamps porosity before calling them, and the checked entry point says so.
  for (Closure c : all_closures) {
    CHECK_THROWS_WITH_AS(checked_force(c, 1e-3, 0.0, 0.1), doctest::Contains("porosity"), sinkhole::Error);
    CHECK_THROWS_WITH_AS(checked_force(c, 1e-3, 1.0, 0.1), doctest::Contains("porosity"), sinkhole::Error);
    CHECK_THROWS_WITH_AS(checked_force(c, 1e-3, 0.4, std::nan("")), doctest::Contains("velocity"), sinkhole::Error);
    CHECK_THROWS_WITH_AS(checked_force(c, 0.0, 0.4, 0.1), doctest::Contains("diameter"), sinkhole::Error);
  }
}

TEST_CASE("ergun_wen_yu_switch_at_n_0_8_is_continuous_with_the_default_blend") {
  // Scan n through the switch in steps of 1e-5: the coefficient changes smoothly (relative
  // change per step bounded by the smooth variation of either branch), for both closures and
  // for a viscous and an inertial speed.
  for (Closure c : {Closure::ergun_wen_yu, Closure::gidaspow})
    for (double u : {1e-6, 0.05, 2.0}) {
      const double d = 1.5e-3;
      double prev = coefficient(c, d, 0.75, u, rho, mu), worst = 0.0;
      for (double n = 0.75 + 1e-5; n <= 0.85; n += 1e-5) {
        const double cur = coefficient(c, d, n, u, rho, mu);
        REQUIRE(std::isfinite(cur));
        worst = std::max(worst, std::abs(cur - prev) / prev);
        prev = cur;
      }
      INFO(name(c), " u = ", u, " largest relative change per 1e-5 in n: ", worst);
      CHECK(worst < 2e-3);
    }
}

TEST_CASE("ergun_wen_yu_sharp_switch_jump_is_bounded_as_documented") {
  // With blend width 0 the printed switch is a jump; Wen–Yu/Ergun at n = 0.8 in the viscous
  // limit is (0.75*24/0.8*0.2*0.8^-2.7) / (150*0.2^2/0.64) = 0.878 (from Eqs. 5.4-5.6).
  const double d = 1.5e-3, n = 0.8;
  const double viscous_expected = (0.75 * 24.0 / 0.8 * 0.2 * std::pow(0.8, -2.7)) / (150.0 * 0.04 / 0.64);
  auto ratio = [&](double u) {
    const double below = ergun_wen_yu_coefficient(d, std::nextafter(n, 0.0), u, rho, mu, 0.0);
    const double above = ergun_wen_yu_coefficient(d, n, u, rho, mu, 0.0);
    return above / below;
  };
  CHECK(ratio(0.0) == doctest::Approx(viscous_expected).epsilon(1e-6));
  CHECK(viscous_expected == doctest::Approx(0.878).epsilon(1e-3));
  for (double u = 1e-9; u < 100.0; u *= 2.0) {
    const double r = ratio(u);
    INFO("u = ", u, " jump ratio ", r);
    CHECK(r > 0.2);  // bounded: never worse than the inertial-limit ratio 0.27 documented
    CHECK(r < 1.0);
  }
}

TEST_CASE("cd_switch_at_re_1000_jumps_by_at_most_the_documented_bound") {
  // Eq. 5.6: C_d = 24 (1 + 0.15 Re^0.687)/Re below 1000, 0.43 above: jump 1.9%; Gidaspow 0.44: 0.4%.
  const double d = 1.5e-3, n = 0.9;
  const double u_switch = 1000.0 * mu / (n * rho * d);
  const double below = wen_yu_cd_speed(d, n, u_switch * (1 - 1e-12), rho, mu, 0.43) / (u_switch * (1 - 1e-12));
  const double cd_printed_below = 24.0 * (1.0 + 0.15 * std::pow(1000.0, 0.687)) / 1000.0;
  CHECK(below == doctest::Approx(cd_printed_below).epsilon(1e-9));
  const double above = wen_yu_cd_speed(d, n, u_switch * (1 + 1e-12), rho, mu, 0.43) / (u_switch * (1 + 1e-12));
  CHECK(above == doctest::Approx(0.43));
  CHECK(std::abs(below - above) / below < 0.02);
  const double above_g = wen_yu_cd_speed(d, n, u_switch * (1 + 1e-12), rho, mu, 0.44) / (u_switch * (1 + 1e-12));
  CHECK(std::abs(below - above_g) / below < 0.005);
  // The whole closures' forces jump by no more than the C_d jump across Re = 1000.
  for (Closure c : {Closure::ergun_wen_yu, Closure::gidaspow}) {
    const double f_lo = force(c, d, n, u_switch * (1 - 1e-12), rho, mu);
    const double f_hi = force(c, d, n, u_switch * (1 + 1e-12), rho, mu);
    INFO(name(c));
    CHECK(std::abs(f_hi - f_lo) / f_lo < 0.02);
  }
  // White's C_d and Di Felice's have no switch: continuous through Re = 1000 and far beyond.
  for (Closure c : {Closure::white, Closure::di_felice}) {
    const double u_re = 1000.0 * mu / (rho * d);
    const double f_lo = force(c, d, n, u_re * (1 - 1e-9), rho, mu);
    const double f_hi = force(c, d, n, u_re * (1 + 1e-9), rho, mu);
    CHECK(std::abs(f_hi - f_lo) / f_lo < 1e-6);
  }
}
