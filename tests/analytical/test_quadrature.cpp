#include <doctest/doctest.h>

#include <sinkhole/analytical/quadrature.hpp>

#include <cmath>

using namespace sinkhole::analytical;

TEST_CASE("gauss_kronrod_integrates_smooth_and_endpoint_singular_functions") {
  const double pi = 3.14159265358979323846;
  auto r1 = quadrature::integrate([](double x) { return 1.0 / (1.0 + x * x); }, 0.0, 1.0, 1e-14, 1e-13);
  CHECK(r1.converged);
  CHECK(std::abs(r1.value - pi / 4.0) < 1e-13);
  // sqrt singularity at the end (the shape of Eq. 6.24's integrand): adaptive bisection copes.
  auto r2 = quadrature::integrate([](double x) { return std::sqrt(x); }, 0.0, 1.0, 1e-300, 1e-10);
  CHECK(r2.converged);
  CHECK(std::abs(r2.value - 2.0 / 3.0) < 1e-9);
  CHECK(r2.evaluations > 15);  // it had to refine
  // The estimate bounds the actual error.
  CHECK(std::abs(r2.value - 2.0 / 3.0) <= r2.error_estimate + 1e-15);
}

TEST_CASE("kronrod_15_is_exact_for_degree_21_polynomials_in_one_segment") {
  // (a loose tolerance stops after the first segment: the Kronrod value alone is exact)
  auto r = quadrature::integrate([](double x) { return std::pow(x, 21) + 3.0 * x * x; }, 0.0, 2.0, 1e12, 1e12);
  const double exact = std::pow(2.0, 22) / 22.0 + 8.0;
  CHECK(r.evaluations == 15);
  CHECK(r.value == doctest::Approx(exact).epsilon(1e-14));
}

TEST_CASE("gauss_legendre_n_points_is_exact_to_degree_2n_minus_1") {
  for (int n : {1, 2, 3, 5, 8, 17}) {
    CAPTURE(n);
    const auto rule = quadrature::gauss_legendre_rule(n);
    double wsum = 0.0;
    for (double w : rule.weights) wsum += w;
    CHECK(wsum == doctest::Approx(2.0).epsilon(1e-14));
    const int deg = 2 * n - 1;
    const double v = quadrature::integrate_fixed([&](double x) { return std::pow(x, deg) + std::pow(x, deg - 1); },
                                                 0.0, 1.0, rule);
    const double exact = 1.0 / (deg + 1) + (deg >= 1 ? 1.0 / deg : 0.0);
    CHECK(v == doctest::Approx(exact).epsilon(1e-13));
  }
}

TEST_CASE("gauss_legendre_converges_exponentially_for_an_analytic_integrand") {
  auto f = [](double x) { return std::exp(x); };
  const double exact = std::exp(1.0) - 1.0;
  double prev = INFINITY;
  for (int n : {1, 2, 3, 4, 5}) {
    const double err = std::abs(quadrature::integrate_fixed(f, 0.0, 1.0, quadrature::gauss_legendre_rule(n)) - exact);
    CHECK(err < prev / 50.0);
    prev = err;
  }
}

TEST_CASE("quadrature_rejects_bad_arguments") {
  CHECK_THROWS_AS(quadrature::gauss_legendre_rule(0), sinkhole::Error);
  CHECK_THROWS_AS(quadrature::integrate([](double x) { return x; }, 0.0, INFINITY), sinkhole::Error);
}
