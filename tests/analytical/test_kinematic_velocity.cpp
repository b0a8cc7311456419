#include <doctest/doctest.h>

#include <sinkhole/analytical/kinematic_velocity.hpp>
#include <sinkhole/analytical/quadrature.hpp>

#include <cmath>
#include <string>

using namespace sinkhole;
using namespace sinkhole::analytical;
namespace u = sinkhole::units;

namespace {
// Slot/orifice D = 10 mm in a bin W = 100 mm, 1.5 mm sand, V_p = 1 cm/s.
constexpr double D = 0.01, W = 0.1, Vp = 0.01, dp = 1.5e-3;
KinematicVelocityParams setup(BinGeometry g) {
  return {g, u::length::from_value(D), u::length::from_value(W), u::velocity::from_value(Vp),
          default_kinematic_constant(g, u::length::from_value(dp))};
}
double v_at(BinGeometry g, double x, double y, double tol = 1e-12) {
  return kinematic_velocity(setup(g), u::length::from_value(x), u::length::from_value(y), tol).v.value();
}
}  // namespace

TEST_CASE("kinematic_constant_defaults_follow_sec_4_3_4") {
  const auto d = u::length::from_value(1e-3);
  CHECK(default_kinematic_constant(BinGeometry::plane, d).value() == doctest::Approx(2.3e-3));
  CHECK(default_kinematic_constant(BinGeometry::axisymmetric, d).value() == doctest::Approx(2.8e-3));
}

TEST_CASE("kinematic_series_solves_the_diffusion_equation_dv_dy_equals_B_laplacian") {
  const double h = 2e-4;
  for (auto g : {BinGeometry::plane, BinGeometry::axisymmetric}) {
    const double B = (g == BinGeometry::plane ? 2.3 : 2.8) * dp;
    for (double x : {0.003, 0.012, 0.03}) {
      for (double y : {0.01, 0.03}) {
        const double dvdy = (v_at(g, x, y + h) - v_at(g, x, y - h)) / (2 * h);
        const double vxx = (v_at(g, x + h, y) - 2 * v_at(g, x, y) + v_at(g, x - h, y)) / (h * h);
        const double vx = (v_at(g, x + h, y) - v_at(g, x - h, y)) / (2 * h);
        const double lap = g == BinGeometry::plane ? vxx : vxx + vx / x;
        CAPTURE(x);
        CAPTURE(y);
        CHECK(dvdy == doctest::Approx(B * lap).epsilon(1e-3).scale(1e-3 * Vp / D));
      }
    }
  }
}

TEST_CASE("kinematic_series_conserves_the_flow_at_every_height") {
  // Mean over the bin cross-section is V_p: the cosine / J0 modes carry no net flow.
  for (double y : {0.002, 0.01, 0.05}) {
    const double plane_mean =
        quadrature::integrate([&](double x) { return v_at(BinGeometry::plane, x, y); }, -0.5 * W, 0.5 * W, 1e-14, 1e-11).value / W;
    CHECK(plane_mean == doctest::Approx(Vp).epsilon(1e-8));
    const double Rb = 0.5 * W;
    const double axi_mean = quadrature::integrate([&](double r) { return v_at(BinGeometry::axisymmetric, r, y) * r; },
                                                  0.0, Rb, 1e-16, 1e-11).value * 2.0 / (Rb * Rb);
    CHECK(axi_mean == doctest::Approx(Vp).epsilon(1e-7));
  }
}

TEST_CASE("kinematic_series_meets_its_boundary_values") {
  // y -> 0: the opening velocity V_o = V_p W/D (plane) or V_p (W/D)^2 (axisymmetric) above the
  // opening and 0 beside it (ERRATA E9); y = 0 returns the boundary value with 0 terms.
  CHECK(v_at(BinGeometry::plane, 0.0, 1e-7, 1e-9) == doctest::Approx(Vp * W / D).epsilon(1e-3));
  CHECK(v_at(BinGeometry::plane, 0.02, 1e-7, 1e-9) == doctest::Approx(0.0).scale(Vp).epsilon(1e-3));
  CHECK(v_at(BinGeometry::axisymmetric, 0.0, 1e-6, 1e-9) == doctest::Approx(Vp * (W / D) * (W / D)).epsilon(1e-2));
  const auto k0 = kinematic_velocity(setup(BinGeometry::plane), u::length::from_value(0.0), u::length::from_value(0.0));
  CHECK(k0.terms == 0);
  CHECK(k0.v.value() == doctest::Approx(Vp * W / D));
  // Far above: plug flow at V_p.
  CHECK(v_at(BinGeometry::plane, 0.03, 2.0) == doctest::Approx(Vp).epsilon(1e-12));
  CHECK(v_at(BinGeometry::axisymmetric, 0.03, 2.0) == doctest::Approx(Vp).epsilon(1e-12));
}

TEST_CASE("kinematic_series_terms_follow_the_tolerance") {
  for (auto g : {BinGeometry::plane, BinGeometry::axisymmetric}) {
    for (double y_over_D : {1.0, 10.0}) {
      const auto y = u::length::from_value(y_over_D * D);
      const auto x = u::length::from_value(0.004);
      const double ref = kinematic_velocity(setup(g), x, y, 1e-15).v.value();
      int prev_terms = 0;
      for (double tol : {1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12}) {
        const auto k = kinematic_velocity(setup(g), x, y, tol);
        CAPTURE(y_over_D);
        CAPTURE(tol);
        CHECK(std::abs(k.v.value() - ref) <= tol * Vp + 1e-15);  // the bound holds
        CHECK(k.tail_bound <= tol);
        CHECK(k.terms >= prev_terms);
        prev_terms = k.terms;
      }
    }
    // Higher up needs fewer terms.
    const auto x = u::length::from_value(0.0);
    CHECK(kinematic_velocity(setup(g), x, u::length::from_value(10 * D), 1e-10).terms <
          kinematic_velocity(setup(g), x, u::length::from_value(D), 1e-10).terms);
  }
}

TEST_CASE("kinematic_velocity_domain_errors_name_the_condition") {
  auto p = setup(BinGeometry::plane);
  auto msg = [&](auto f) {
    try {
      f();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const auto zero = u::length::from_value(0.0), y = u::length::from_value(0.01);
  CHECK(msg([&] { kinematic_velocity(p, u::length::from_value(0.2), y); }).find("W/2") != std::string::npos);
  CHECK(msg([&] { kinematic_velocity(p, zero, u::length::from_value(-1.0)); }).find("y") != std::string::npos);
  CHECK(msg([&] { kinematic_velocity(p, zero, y, 0.0); }).find("tolerance") != std::string::npos);
  p.bin_width = u::length::from_value(0.005);
  CHECK(msg([&] { kinematic_velocity(p, zero, y); }).find("bin width") != std::string::npos);
}
