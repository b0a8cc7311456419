#include <doctest/doctest.h>

#include <sinkhole/analytical/free_fall_arch.hpp>

#include <cmath>
#include <string>

using namespace sinkhole;
using namespace sinkhole::analytical;
namespace u = sinkhole::units;

namespace {
struct Row {
  double dp_mm, D_mm, n, phi_deg, measured, q_approx_engine;
};
// Table 6.1 (inputs and measured flows, m^3/s/m) and the corrected model's own Eq. 6.25 values
// (ERRATA E16: it under-predicts the measurements; pinned so a change is noticed, compared in
// docs/analytical.md).
constexpr Row table_6_1[] = {{2.27, 25, 0.35, 25.3, 6.22e-3, 4.0211e-3}, {1.53, 25, 0.35, 25.6, 7.28e-3, 5.1829e-3},
                             {0.99, 25, 0.36, 21.4, 8.22e-3, 5.4442e-3}, {0.55, 25, 0.36, 22.9, 8.57e-3, 5.8558e-3},
                             {1.50, 9, 0.40, 36.0, 7.51e-4, 5.3657e-4},  {0.97, 9, 0.40, 36.0, 9.98e-4, 6.5534e-4}};

FreeFallArchParams params(const Row& r) {
  FreeFallArchParams p;
  p.grain_diameter = u::length::from_value(r.dp_mm * 1e-3);
  p.opening_width = u::length::from_value(r.D_mm * 1e-3);
  p.porosity = r.n;
  p.friction_angle = r.phi_deg * u::deg;
  return p;
}
}  // namespace

TEST_CASE("arch_solution_satisfies_eq_6_20_the_chord_condition_and_eq_6_21") {
  for (const auto& row : table_6_1) {
    const auto a = free_fall_arch(params(row));
    CAPTURE(row.dp_mm);
    REQUIRE(a.arch);
    const double th = a.theta.value(), dth = a.dtheta.value(), t = std::tan(row.phi_deg * constants::pi / 180.0);
    const double dp = row.dp_mm * 1e-3, D0 = row.D_mm * 1e-3 - 1.5 * dp;
    const double lhs = 2.0 * (std::cos(dth) + t * std::sin(dth)) / (a.m * (a.M - 2.0) * (std::sin(dth) + t * std::cos(dth)));
    const double rhs = (std::cos(th) - t * std::sin(th)) / (std::sin(th) + t * std::cos(th));
    CHECK(lhs == doctest::Approx(rhs).epsilon(1e-9));                                  // Eq. 6.20
    CHECK(a.M == doctest::Approx(th / std::sin(0.5 * dth)).epsilon(1e-12));              // Eq. 6.13
    CHECK(a.R.value() == doctest::Approx(dp / (2.0 * std::sin(0.5 * dth))).epsilon(1e-12));  // Eq. 6.12
    CHECK(2.0 * a.R.value() * std::sin(th) == doctest::Approx(D0).epsilon(1e-9));        // chord (E16)
    CHECK(a.s0.value() == doctest::Approx(a.R.value() * (1.0 - std::cos(th))).epsilon(1e-9));  // Eq. 6.21
    // Parity bookkeeping (E17): a consistent root has m = 2 for odd round(M), 1 for even.
    if (a.parity_consistent) CHECK(a.m == (std::llround(a.M) % 2 != 0 ? 2 : 1));
    CHECK((a.m == 1 || a.m == 2));
  }
}

TEST_CASE("arch_model_under_predicts_table_6_1_errata_e16") {
  for (const auto& row : table_6_1) {
    const auto a = free_fall_arch(params(row));
    CAPTURE(row.dp_mm);
    CAPTURE(row.D_mm);
    CHECK(a.q_approx.value() == doctest::Approx(row.q_approx_engine).epsilon(1e-4));  // the model's own value
    // Both discharge forms under-predict every measured row (by 16-50%).
    for (double q : {a.q_approx.value(), a.q_integral.value()}) {
      const double under = 1.0 - q / row.measured;
      CHECK(under > 0.16);
      CHECK(under < 0.50);
    }
    // The 0.06 m apex height of Sec. 6.3 is not reproduced (ERRATA E18): s0 is millimetres.
    CHECK(a.s0.value() < 0.02);
  }
}

TEST_CASE("eq_6_24_tends_to_eq_6_25_as_D0_over_R_goes_to_zero") {
  // Fixed theta, R fixed, D0 -> 0: h(x) -> constant s0 = R - D0/(2 tan theta) and the relative
  // difference falls like (D0/R)^2 / 48 (second order).
  const double R = 0.01, theta = 0.6, n = 0.4, g = 9.81;
  double prev = 0.0;
  for (double ratio : {0.4, 0.2, 0.1, 0.05, 0.025}) {
    const double D0 = ratio * R, s0 = R - 0.5 * D0 / std::tan(theta);
    const double qi = arch_detail::discharge_integral(R, D0, theta, n, g, 1e-13).value;
    const double qa = arch_detail::discharge_approx(s0, D0, n, g);
    const double err = 1.0 - qi / qa;
    CAPTURE(ratio);
    CHECK(err > 0.0);
    CHECK(err == doctest::Approx(ratio * ratio * R / (48.0 * s0)).epsilon(0.1));
    if (prev > 0.0) CHECK(err < prev / 3.5);  // second order
    prev = err;
  }
}

TEST_CASE("eq_6_24_over_6_25_tends_to_pi_over_4_on_a_shallow_chord_arch") {
  // Under the chord condition h(x) is a parabola as theta -> 0, so 6.24/6.25 -> pi/4: Eq. 6.25's
  // "h = s0 constant" is not the D0 << R limit of an arch that spans the opening.
  const double R = 0.01, n = 0.4, g = 9.81;
  for (double theta : {1e-2, 1e-3}) {
    const double D0 = 2.0 * R * std::sin(theta), s0 = R * (1.0 - std::cos(theta));
    const double ratio = arch_detail::discharge_integral(R, D0, theta, n, g, 1e-12).value /
                         arch_detail::discharge_approx(s0, D0, n, g);
    CHECK(ratio == doctest::Approx(constants::pi / 4.0).epsilon(1e-3));
  }
}

TEST_CASE("eq_6_24_clips_negative_heights_errata_e19") {
  // Offset above the circle everywhere: h < 0 on the whole opening -> Q = 0, not NaN.
  const auto r = arch_detail::discharge_integral(0.01, 0.02, 0.1, 0.4, 9.81);
  CHECK(r.value == 0.0);
  // Partly negative: finite and below the unclipped-free estimate with s0.
  const auto r2 = arch_detail::discharge_integral(0.01, 0.019, 0.8, 0.4, 9.81);
  CHECK(std::isfinite(r2.value));
  CHECK(r2.value > 0.0);
}

TEST_CASE("no_arch_is_a_result_not_a_crash") {
  Row narrow{2.0, 6.5, 0.4, 30.0, 0.0, 0.0};  // D0 = 3.5 mm < 2 d_p
  const auto a = free_fall_arch(params(narrow));
  CHECK_FALSE(a.arch);
  CHECK_FALSE(a.reason.empty());
  CHECK(a.q_integral.value() == 0.0);
  CHECK(a.q_approx.value() == 0.0);
  Row closed{2.0, 2.0, 0.4, 30.0, 0.0, 0.0};  // D0 < 0
  CHECK_FALSE(free_fall_arch(params(closed)).arch);
  Row no_root{2.0, 7.92, 0.4, 15.6, 0.0, 0.0};  // D0 = 2.46 d_p: Eq. 6.20 has no root with M > 2
  const auto b = free_fall_arch(params(no_root));
  CHECK_FALSE(b.arch);
  CHECK(b.reason.find("Eq. 6.20") != std::string::npos);
}

TEST_CASE("arch_domain_errors_name_the_condition") {
  Row r = table_6_1[0];
  r.phi_deg = 0.0;
  std::string msg;
  try {
    free_fall_arch(params(r));
  } catch (const Error& e) {
    msg = e.what();
  }
  CHECK(msg.find("friction angle") != std::string::npos);
  r = table_6_1[0];
  r.n = 1.0;
  CHECK_THROWS_AS(free_fall_arch(params(r)), Error);
}
