#include <doctest/doctest.h>

#include <sinkhole/analytical/dimensionless.hpp>

#include <array>
#include <cmath>
#include <vector>

using namespace sinkhole;
using namespace sinkhole::analytical;
namespace u = sinkhole::units;

TEST_CASE("pore_length_and_reynolds_number_match_sec_5_3") {
  // Sec. 5.3: n = 0.4 gives L_pore = 0.7 d_p; u_f = 0.006 m/s, d_p = 1.5 mm gives Re = 6.3.
  const auto d = u::length::from_value(1.5e-3);
  CHECK(pore_length(d, 0.4).value() / d.value() == doctest::Approx(0.70).epsilon(0.01));
  const double re = pore_reynolds_number(u::velocity::from_value(0.006), d, 0.4);
  CHECK(re == doctest::Approx(6.3).epsilon(0.01));
  CHECK(darcy_valid(re));
}

TEST_CASE("darcy_validity_ends_at_reynolds_10") {
  CHECK(darcy_valid(9.99));
  CHECK_FALSE(darcy_valid(10.0));
  // Re is linear in the velocity: 10/6.34 times the Sec. 5.3 velocity reaches the limit.
  const auto d = u::length::from_value(1.5e-3);
  const double re1 = pore_reynolds_number(u::velocity::from_value(0.001), d, 0.4);
  CHECK(pore_reynolds_number(u::velocity::from_value(0.002), d, 0.4) == doctest::Approx(2.0 * re1));
  CHECK(pore_reynolds_number(u::velocity::from_value(-0.001), d, 0.4) == doctest::Approx(re1));  // |u_f|
}

TEST_CASE("pore_length_grows_with_porosity") {
  const auto d = u::length::from_value(1e-3);
  double previous = 0.0;
  for (double n = 0.2; n < 0.9; n += 0.1) {
    const double L = pore_length(d, n).value();
    CHECK(L > previous);
    previous = L;
  }
  CHECK_THROWS_AS((void)pore_length(d, 1.0), Error);
}

TEST_CASE("darcy_stable_step_is_eq_b_2_in_1d_and_sums_directions_in_nd") {
  const double n = 0.4, k = 0.025, beta = 4.4e-10, gamma = 9810.0, dx = 1.7e-3;
  const auto K = u::hydraulic_conductivity::from_value(k);
  const auto h = u::length::from_value(dx);
  const double b2 = n * beta * gamma * dx * dx / (2.0 * k);  // Eq. B.2, one direction
  CHECK(darcy_stable_step<1>(n, K, {h}).value() == doctest::Approx(b2));
  CHECK(darcy_stable_step<2>(n, K, {h, h}).value() == doctest::Approx(b2 / 2.0));
  CHECK(darcy_stable_step<3>(n, K, {h, h, h}).value() == doctest::Approx(b2 / 3.0));
}

namespace {
// Growth of the checkerboard mode of the explicit 2D scheme phi += D dt lap(phi) on a periodic
// grid: the independent check of ERRATA E15 (the fastest mode is the first to go unstable).
double checkerboard_growth(double diffusivity, double dt, double dx, double dy, int steps) {
  const int nx = 8, ny = 8;
  std::vector<double> phi(nx * ny), next(nx * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) phi[j * nx + i] = ((i + j) % 2 == 0) ? 1.0 : -1.0;
  for (int s = 0; s < steps; ++s) {
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        auto at = [&](int a, int b) { return phi[((b + ny) % ny) * nx + (a + nx) % nx]; };
        const double lap = (at(i + 1, j) - 2 * at(i, j) + at(i - 1, j)) / (dx * dx) +
                           (at(i, j + 1) - 2 * at(i, j) + at(i, j - 1)) / (dy * dy);
        next[j * nx + i] = at(i, j) + diffusivity * dt * lap;
      }
    phi.swap(next);
  }
  return std::abs(phi[0]);
}
}  // namespace

TEST_CASE("darcy_stable_step_bounds_the_explicit_scheme_and_printed_b_2_does_not") {
  const double n = 0.4, k = 0.025, beta = 4.4e-10, gamma = 9810.0, dx = 2e-3, dy = 3e-3;
  const double diffusivity = k / (n * beta * gamma);  // Eq. B.1: d(phi)/dt = k/(n beta gamma) lap(phi)
  const double dt = darcy_stable_step<2>(n, u::hydraulic_conductivity::from_value(k),
                                         {u::length::from_value(dx), u::length::from_value(dy)})
                        .value();
  CHECK(checkerboard_growth(diffusivity, 0.99 * dt, dx, dy, 200) < 1.0);
  CHECK(checkerboard_growth(diffusivity, 1.01 * dt, dx, dy, 200) > 1.0);
  // Eq. B.2 as printed (min over directions of the 1D bound) is larger, and unstable.
  const double printed = std::min(n * beta * gamma * dx * dx / (2 * k), n * beta * gamma * dy * dy / (2 * k));
  CHECK(printed > dt);
  CHECK(checkerboard_growth(diffusivity, printed, dx, dy, 200) > 1e3);
}
