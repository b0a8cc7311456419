// Forchheimer (non-Darcy) steady flow, darcy/forchheimer.hpp, against the 1D column and the
// radial flow between two circles, both solvable in closed form for |i| = |q|/k + b |q|^2; the
// Darcy limit b = 0; a slot-like Re ~ 1e4 case for mass balance and convergence; the errors.
#include <doctest/doctest.h>

#include <cmath>
#include <sinkhole/darcy.hpp>
#include <sinkhole/darcy/forchheimer.hpp>

using namespace sinkhole;
using namespace sinkhole::darcy;
using constants::pi;

namespace forchheimer_test {

SolverOptions tight() {
  SolverOptions o;
  o.tolerance = 1e-13;
  return o;
}
ForchheimerOptions strict() {
  ForchheimerOptions o;
  o.tolerance = 1e-12;
  o.max_passes = 400;
  return o;
}
// the positive root of A Q + B Q^2 = dphi
double root(double A, double B, double dphi) { return 2.0 * dphi / (A + std::sqrt(A * A + 4.0 * B * dphi)); }

template <int D>
std::array<std::vector<double>, D> conductivities(const Flow<Cartesian<D>>& f) { return f.fields().conductivity; }

struct Radial {
  double head_error, q_error;
  int passes;
};

// Radial flow from the circle r2 (head phi2) into r1 (phi1), quarter annulus, uniform k and b:
// q(r) = Q / (2 pi r), dphi/dr = q/k + b q^2, so phi2 - phi1 = A Q + B Q^2 with
// A = ln(r2/r1) / (2 pi k), B = b (1/r1 - 1/r2) / (4 pi^2).
Radial radial(int nr, double b) {
  const double r1 = 0.025, r2 = 0.25, k = 0.074, phi1 = 0.1, phi2 = 0.6;
  auto g = Grid<Polar>::uniform(Polar{}, {r1, 0.0}, {r2, pi / 2}, {nr, 3});
  Flow<Polar> flow(g, k);
  auto inner = flow.boundary().add_head("inner", {0, false}, phi1);
  flow.boundary().add_head("outer", {0, true}, phi2);
  const auto lin = flow.fields().conductivity;
  const auto rep = solve_steady_forchheimer(flow, lin, std::vector<double>(g.size(), b), strict(), tight());
  const double A = std::log(r2 / r1) / (2 * pi * k), B = b * (1 / r1 - 1 / r2) / (4 * pi * pi);
  const double Q = root(A, B, phi2 - phi1);
  double err = 0;
  for (std::size_t c = 0; c < g.size(); ++c) {
    const double r = g.cell_centre(c)[0];
    const double exact = phi1 + Q / (2 * pi * k) * std::log(r / r1) + b * Q * Q / (4 * pi * pi) * (1 / r1 - 1 / r);
    err = std::max(err, std::abs(flow.head()[c] - exact));
  }
  return {err, std::abs(4.0 * flow.patch_outflow(inner) / Q - 1.0), rep.passes};
}

}  // namespace forchheimer_test
using namespace forchheimer_test;

TEST_CASE("forchheimer_column_gives_the_root_of_the_quadratic_law_and_a_linear_head") {
  // graded cells; i = q/k + b q^2 with q uniform: the FV solution is exact
  auto g = Grid<Cartesian<2>>(Cartesian<2>{}, {graded_edges(0, 0.05, 5, 1.2), graded_edges(0, 0.2, 30, 1.07)});
  const double k = 0.074, n = 0.4, d = 1.52e-3, b = ergun_inertial_coefficient(n, d);
  CHECK(b == doctest::Approx(1.75 * 0.6 / (9.81 * 0.064 * 1.52e-3)));
  Flow<Cartesian<2>> flow(g, k);
  flow.boundary().add_head("bottom", {1, false}, 0.1);
  auto top = flow.boundary().add_head("top", {1, true}, 0.5);
  const auto lin = conductivities(flow);
  const auto rep = solve_steady_forchheimer(flow, lin, std::vector<double>(g.size(), b), strict(), tight());
  MESSAGE(rep.summary());
  CHECK(rep.converged);
  const double i = 0.4 / 0.2, q = root(1.0 / k, b, i);  // here i = 2, q = 0.0376 m/s against k i = 0.148
  CHECK(q < 0.3 * k * i);
  CHECK(-flow.patch_outflow(top) / 0.05 == doctest::Approx(q).epsilon(1e-9));
  double err = 0;
  for (std::size_t c = 0; c < g.size(); ++c) err = std::max(err, std::abs(flow.head()[c] - (0.1 + i * g.cell_centre(c)[1])));
  CHECK(err < 1e-10);
  CHECK(rep.smallest_ratio == doctest::Approx(q / (k * i)).epsilon(1e-9));
}

TEST_CASE("forchheimer_with_b_zero_is_the_linear_solve_and_small_b_tends_to_it") {
  auto g = Grid<Cartesian<2>>::uniform(Cartesian<2>{}, {0, 0}, {0.1, 0.1}, {16, 16});
  Flow<Cartesian<2>> flow(g, 2e-3);
  auto in = flow.boundary().add_head("left", {0, false}, 0.3);
  flow.boundary().add_head("top", {1, true}, 0.0);
  flow.solve_steady(tight());
  const double q_darcy = -flow.patch_outflow(in);  // the inflow at the left
  const auto lin = conductivities(flow);
  flow.set_head(0.0);
  auto rep = solve_steady_forchheimer(flow, lin, std::vector<double>(g.size(), 0.0), strict(), tight());
  CHECK(rep.passes == 1);
  CHECK(-flow.patch_outflow(in) == doctest::Approx(q_darcy).epsilon(1e-12));
  // b k |q| ~ 1e-4: within 2e-4 of Darcy, and below it
  rep = solve_steady_forchheimer(flow, lin, std::vector<double>(g.size(), 0.5), strict(), tight());
  const double q = -flow.patch_outflow(in);
  MESSAGE("b = 0.5: " << rep.summary() << "; inflow " << q << " against Darcy's " << q_darcy);
  CHECK(q < q_darcy);
  CHECK(q > (1.0 - 2e-4) * q_darcy);
}

TEST_CASE("forchheimer_radial_flow_converges_at_second_order_to_the_closed_form") {
  // b of 1.52 mm sand at n = 0.4 with the thesis's k0 = 0.074 m/s: the flow is 5x below Darcy's
  const double b = ergun_inertial_coefficient(0.4, 1.52e-3);
  std::vector<Radial> res;
  for (int n : {32, 64, 128, 256}) res.push_back(radial(n, b));
  for (std::size_t j = 1; j < res.size(); ++j) {
    const double order = std::log2(res[j - 1].head_error / res[j].head_error);
    MESSAGE("Forchheimer radial: head error " << res[j].head_error << " (order " << order << "), Q error "
                                              << res[j].q_error << ", " << res[j].passes << " passes");
    CHECK(std::abs(order - 2.0) <= 0.2);
  }
  CHECK(res.back().q_error < 1e-3);
}

TEST_CASE("forchheimer_at_a_slot_with_re_1e4_converges_closes_mass_and_stays_below_darcy") {
  // the crown slot of slot-2d-14T on the Polar grid (as the mass-balance test of test_accuracy.cpp)
  const double rp = 0.025, slot = 0.009, yc = 0.025, half = 0.5 * slot / rp;
  std::vector<double> th = refined_edges(0, pi, pi / 2 - half, pi / 2 + half, half / 4, 1.08);
  auto g = Grid<Polar>(Polar(Vec<2>(0, yc)), {graded_edges(rp, 0.25, 40, 1.06), th});
  Flow<Polar> flow(g, 0.074);
  auto top = flow.boundary().add_head("surface", {0, true}, 0.45);
  auto defect = flow.boundary().add_defect("slot", {0, false}, [&](const Vec<2>& x) {
    return std::abs(std::atan2(x[1] - yc, x[0]) - pi / 2) < half;
  });
  flow.set_head(0.45);
  flow.solve_steady(tight());
  const double q_darcy = flow.patch_outflow(defect);
  const double re_darcy = flow.pore_reynolds(1.52e-3).max_reynolds;
  const auto lin = flow.fields().conductivity;
  ForchheimerOptions o;
  o.tolerance = 1e-8;
  const auto rep = solve_steady_forchheimer(flow, lin, std::vector<double>(g.size(), ergun_inertial_coefficient(0.4, 1.52e-3)), o, tight());
  const double q = flow.patch_outflow(defect);
  MESSAGE(rep.summary() << "; Q_w " << q << " m^2/s against Darcy's " << q_darcy << " (max pore Re " << re_darcy
                        << " -> " << flow.pore_reynolds(1.52e-3).max_reynolds << ")");
  CHECK(re_darcy > 1e3);
  CHECK(rep.converged);
  CHECK(std::isfinite(q));
  CHECK(q > 0.0);
  CHECK(q < 0.5 * q_darcy);
  CHECK(rep.smallest_ratio > 0.0);
  CHECK(rep.smallest_ratio < 0.1);
  CHECK(std::abs(q + flow.patch_outflow(top)) <= 1e-10 * q);
  CHECK(std::abs(flow.mass_balance().imbalance()) <= 1e-10 * q);
}

TEST_CASE("forchheimer_bad_input_and_no_convergence_get_clear_errors") {
  auto g = Grid<Cartesian<2>>::uniform(Cartesian<2>{}, {0, 0}, {0.1, 0.1}, {8, 8});
  Flow<Cartesian<2>> flow(g, 0.074);
  flow.boundary().add_head("left", {0, false}, 0.5);
  flow.boundary().add_head("right", {0, true}, 0.0);
  const auto lin = conductivities(flow);
  CHECK_THROWS_WITH(solve_steady_forchheimer(flow, lin, std::vector<double>(3, 1.0)),
                    doctest::Contains("b has 3 values for 64 cells"));
  CHECK_THROWS_WITH(solve_steady_forchheimer(flow, lin, std::vector<double>(g.size(), -1.0)),
                    doctest::Contains("must be finite and >= 0"));
  CHECK_THROWS_WITH(ergun_inertial_coefficient(0.0, 1e-3), doctest::Contains("porosity"));
  ForchheimerOptions one;
  one.max_passes = 2;
  CHECK_THROWS_WITH(solve_steady_forchheimer(flow, lin, std::vector<double>(g.size(), 1e3), one),
                    doctest::Contains("not converged after 2 passes"));
  one.throw_on_failure = false;
  const auto rep = solve_steady_forchheimer(flow, lin, std::vector<double>(g.size(), 1e3), one);
  CHECK_FALSE(rep.converged);
  CHECK(rep.summary().find("NOT converged") != std::string::npos);
}
