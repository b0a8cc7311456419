#include <doctest/doctest.h>

#include <sinkhole/analytical/lambert_w.hpp>

#include <cmath>
#include <limits>
#include <string>

using namespace sinkhole;
using namespace sinkhole::analytical;

TEST_CASE("lambert_w0_satisfies_w_exp_w_equals_x_over_its_domain") {
  const double eps = std::numeric_limits<double>::epsilon();
  const double x_branch = -0.36787944117144232160;
  // Near the branch point (x = -1/e + delta), through 0, up to 1e300.
  for (double delta : {1e-15, 1e-12, 1e-9, 1e-6, 1e-3, 0.05, 0.2, 0.3}) {
    const double x = x_branch + delta;
    const double w = lambert_w0(x);
    CAPTURE(x);
    CHECK(w >= -1.0);
    CHECK(std::abs(w * std::exp(w) - x) <= 16.0 * eps);
  }
  for (double x = -0.3; x <= 3.0; x += 0.01) {
    const double w = lambert_w0(x);
    CAPTURE(x);
    CHECK(std::abs(w * std::exp(w) - x) <= 8.0 * eps * std::max(1.0, std::abs(x)));
  }
  for (double x = 3.0; x < 1e300; x *= 7.3) {
    const double w = lambert_w0(x);
    CAPTURE(x);
    // w e^w = x  <=>  w + ln w = ln x (no overflow for large x)
    CHECK(std::abs(w + std::log(w) - std::log(x)) <= 8.0 * eps * std::log(x));
  }
}

TEST_CASE("lambert_w0_known_values") {
  CHECK(lambert_w0(0.0) == 0.0);
  CHECK(lambert_w0(1.0) == doctest::Approx(0.56714329040978387).epsilon(1e-15));  // omega constant
  CHECK(lambert_w0(std::exp(1.0)) == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(lambert_w0(-std::log(2.0) / 2.0) == doctest::Approx(-std::log(2.0)).epsilon(1e-14));  // -ln2 e^-ln2
  CHECK(lambert_w0(2.0 * std::exp(2.0)) == doctest::Approx(2.0).epsilon(1e-15));
}

TEST_CASE("lambert_w0_branch_point_is_minus_one_and_below_it_is_an_error") {
  const double x_branch = -1.0 / std::exp(1.0);
  CHECK(lambert_w0(x_branch) == doctest::Approx(-1.0).epsilon(1e-7));  // x is -1/e to rounding
  CHECK(lambert_w0_plus_one(0.0) == 0.0);
  std::string msg;
  try {
    lambert_w0(-0.4);
  } catch (const Error& e) {
    msg = e.what();
  }
  CHECK(msg.find("-1/e") != std::string::npos);
  CHECK_THROWS_AS(lambert_w0(NAN), Error);
  CHECK_THROWS_AS(lambert_w0_plus_one(-1e-3), Error);
}

TEST_CASE("lambert_w0_series_limits") {
  // Near the branch point: W0 = -1 + p - p^2/3 + O(p^3), p = sqrt(2 (1 + e x)); the remainder
  // divided by p^3 tends to 11/72.
  for (double q : {1e-4, 1e-6, 1e-8}) {
    const double p = std::sqrt(2.0 * q);
    const double w1 = lambert_w0_plus_one(q);  // 1 + W0 at full relative precision
    CAPTURE(q);
    CHECK((w1 - (p - p * p / 3.0)) / (p * p * p) == doctest::Approx(11.0 / 72.0).epsilon(1e-2));
  }
  // Near 0: W0 = x - x^2 + 3/2 x^3 + O(x^4).
  for (double x : {1e-2, 1e-3, -1e-3}) {
    CAPTURE(x);
    CHECK((lambert_w0(x) - (x - x * x)) / (x * x * x) == doctest::Approx(1.5).epsilon(0.05));
  }
  // Large x: W0 = L1 - L2 + L2/L1 + O((L2/L1)^2), L1 = ln x, L2 = ln L1.
  for (double x : {1e50, 1e100, 1e300}) {
    const double l1 = std::log(x), l2 = std::log(l1);
    CAPTURE(x);
    CHECK(std::abs(lambert_w0(x) - (l1 - l2 + l2 / l1)) < 2.0 * (l2 / l1) * (l2 / l1));
  }
}

TEST_CASE("branch_series_coefficients_follow_the_corless_recurrence") {
  // mu_k = (k-1)/(k+1) (mu_{k-2}/2 + alpha_{k-2}/4) - alpha_k/2 - mu_{k-1}/(k+1),
  // alpha_k = sum_{j=2}^{k-1} mu_j mu_{k+1-j}, alpha_0 = 2, alpha_1 = -1, mu_0 = -1, mu_1 = 1.
  double mu[13] = {-1.0, 1.0}, alpha[13] = {2.0, -1.0};
  for (int k = 2; k < 13; ++k) {
    alpha[k] = 0.0;
    for (int j = 2; j <= k - 1; ++j) alpha[k] += mu[j] * mu[k + 1 - j];
    mu[k] = (k - 1.0) / (k + 1.0) * (mu[k - 2] / 2.0 + alpha[k - 2] / 4.0) - alpha[k] / 2.0 - mu[k - 1] / (k + 1.0);
  }
  for (int k = 0; k < 13; ++k) {
    CAPTURE(k);
    CHECK(lambert_detail::mu[k] == doctest::Approx(mu[k]).epsilon(1e-12));
  }
  // The series and the iteration agree where both are accurate.
  const double q = 0.02, p = std::sqrt(2.0 * q);
  CHECK(lambert_w0_branch_series_plus_one(p, 12) == doctest::Approx(1.0 + lambert_w0((q - 1.0) / std::exp(1.0))).epsilon(1e-12));
}

TEST_CASE("lambert_w0_plus_one_keeps_relative_precision_at_the_branch_point") {
  // For q -> 0, 1 + W0 ~ sqrt(2 q): computing 1 + lambert_w0(x) would lose every digit.
  const double q = 1e-24, p = std::sqrt(2.0 * q);
  CHECK(lambert_w0_plus_one(q) == doctest::Approx(p - p * p / 3.0).epsilon(1e-14));
  // Continuity across the switches between series, Halley on 1 + W and W itself (p = 0.1, 1).
  for (double q0 : {0.005, 0.5}) {
    CAPTURE(q0);
    CHECK(lambert_w0_plus_one(q0 * (1 - 1e-12)) == doctest::Approx(lambert_w0_plus_one(q0 * (1 + 1e-12))).epsilon(1e-11));
  }
  // Each branch satisfies (u - 1) e^(u - 1) = x = (q - 1)/e to rounding: (1 - u) e^u = 1 - q.
  for (double q : {1e-6, 1e-3, 0.004, 0.01, 0.1, 0.3, 0.49, 0.6, 2.0}) {
    const double u = lambert_w0_plus_one(q);
    CAPTURE(q);
    const double em1 = std::expm1(u);
    const double rounding = 8.0 * std::numeric_limits<double>::epsilon() * (u + std::abs(em1) * (1.0 + u) + q);
    CHECK(std::abs(em1 - u - u * em1 + q) <= rounding);
  }
}
