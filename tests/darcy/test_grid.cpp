// Darcy grid: geometry of the coordinate types, 1D columns exact to round-off, permeability
// from porosity, pore Reynolds number, velocity sign and the error messages.
#include <doctest/doctest.h>

#include <cmath>
#include <sinkhole/darcy.hpp>

using namespace sinkhole;
using namespace sinkhole::darcy;
using constants::pi;

namespace {
const LinearSolver all_solvers[] = {LinearSolver::multigrid_cg, LinearSolver::multigrid, LinearSolver::cg_ichol,
                                    LinearSolver::cg_jacobi};
}

TEST_CASE("column_2d_linear_head_is_exact_to_round_off_for_every_solver") {
  // non-uniform spacing in both axes: the FV solution of a linear head is still exact
  auto g = Grid<Cartesian<2>>(Cartesian<2>{}, {graded_edges(0, 0.3, 7, 1.3), graded_edges(0, 1.0, 40, 1.05)});
  Flow<Cartesian<2>> flow(g, 2e-3);
  flow.boundary().add_head("bottom", {1, false}, 0.2);
  flow.boundary().add_head("top", {1, true}, 0.7);
  for (auto s : all_solvers) {
    flow.set_head(0.0);
    SolverOptions o;
    o.solver = s;
    o.tolerance = 1e-14;
    auto rep = flow.solve_steady(o);
    CAPTURE(rep.summary());
    CHECK(rep.converged);
    double err = 0;
    for (std::size_t c = 0; c < g.size(); ++c)
      err = std::max(err, std::abs(flow.head()[c] - (0.2 + 0.5 * g.cell_centre(c)[1])));
    CHECK(err < 1e-12);
    // q = -k dphi/dy = -2e-3 * 0.5 (downwards: ERRATA E22's minus sign)
    const auto q = flow.cell_velocity();
    for (std::size_t c = 0; c < g.size(); ++c) {
      CHECK(q[c][1] == doctest::Approx(-1e-3).epsilon(1e-10));
      CHECK(std::abs(q[c][0]) < 1e-15);
    }
    const auto grad = flow.head_gradient();
    CHECK(grad[0][1] == doctest::Approx(0.5).epsilon(1e-10));
  }
}

TEST_CASE("column_3d_linear_head_is_exact_to_round_off") {
  auto g = Grid<Cartesian<3>>::uniform({}, {0, 0, 0}, {0.2, 0.3, 0.5}, {5, 6, 24});
  Flow<Cartesian<3>> flow(g, 1e-4);
  flow.boundary().add_head("bottom", {2, false}, 1.0);
  flow.boundary().add_head("top", {2, true}, 0.25);
  for (auto s : all_solvers) {
    flow.set_head(0.0);
    SolverOptions o;
    o.solver = s;
    o.tolerance = 1e-14;
    auto rep = flow.solve_steady(o);
    CAPTURE(rep.summary());
    double err = 0;
    for (std::size_t c = 0; c < g.size(); ++c)
      err = std::max(err, std::abs(flow.head()[c] - (1.0 - 1.5 * g.cell_centre(c)[2])));
    CHECK(err < 1e-12);
  }
  // outflow through the top = k * A * dphi/L
  const double Q = 1e-4 * 0.2 * 0.3 * 0.75 / 0.5;
  CHECK(flow.patch_outflow(flow.boundary().find("top")) == doctest::Approx(Q).epsilon(1e-10));
  CHECK(flow.patch_outflow(flow.boundary().find("bottom")) == doctest::Approx(-Q).epsilon(1e-10));
}

TEST_CASE("coordinate_volumes_and_areas_sum_to_the_exact_shapes") {
  auto p = Grid<Polar>(Polar(Vec<2>(0.1, 0.2)), {graded_edges(0.025, 0.5, 13, 1.2), uniform_edges(0, pi, 17)});
  double v = 0;
  for (std::size_t c = 0; c < p.size(); ++c) v += p.cell_volume(c);
  CHECK(v == doctest::Approx(0.5 * pi * (0.25 - 0.025 * 0.025)).epsilon(1e-12));
  double inner = 0;
  for (std::size_t c : p.boundary_cells({0, false})) inner += p.face_area(c, {0, false});
  CHECK(inner == doctest::Approx(pi * 0.025).epsilon(1e-12));

  auto a = Grid<Axisymmetric>::uniform(Axisymmetric{}, {0, -1}, {0.3, 0.2}, {9, 11});
  v = 0;
  for (std::size_t c = 0; c < a.size(); ++c) v += a.cell_volume(c);
  CHECK(v == doctest::Approx(pi * 0.09 * 1.2).epsilon(1e-12));
  for (std::size_t c : a.boundary_cells({0, false})) CHECK(a.face_area(c, {0, false}) == 0.0);  // the axis

  auto c3 = Grid<Cartesian<3>>::uniform({}, {0, 0, 0}, {1, 2, 3}, {2, 3, 4});
  v = 0;
  for (std::size_t c = 0; c < c3.size(); ++c) v += c3.cell_volume(c);
  CHECK(v == doctest::Approx(6.0));
}

TEST_CASE("locate_maps_cartesian_points_to_the_cell_that_contains_them") {
  auto p = Grid<Polar>(Polar(Vec<2>(0.0, 0.2)), {graded_edges(0.025, 0.3, 20, 1.1), uniform_edges(0, pi, 36)});
  for (std::size_t c = 0; c < p.size(); c += 7) CHECK(p.locate(p.cell_centre_cartesian(c)) == c);
  CHECK(p.locate(Vec<2>(0.0, 0.2)) == Grid<Polar>::npos);           // inside the pipe
  CHECK(p.locate(Vec<2>(0.0, 0.2 - 0.1)) == Grid<Polar>::npos);     // below theta = 0
  CHECK(p.locate(Vec<2>(0.0, 0.2 + 0.1)) != Grid<Polar>::npos);     // above the crown

  auto a = Grid<Axisymmetric>::uniform(Axisymmetric(Vec<2>(1.0, 2.0)), {0, 0}, {0.5, 1}, {10, 10});
  const auto cell = a.locate(Vec<3>(1.0, 2.0 + 0.26, 0.55));  // r = 0.26 in the +y azimuth
  CHECK(cell == a.index({5, 5}));

  auto g = Grid<Cartesian<3>>(Cartesian<3>{}, {refined_edges(-1, 1, -0.1, 0.1, 0.01, 1.2), uniform_edges(0, 1, 5),
                                               uniform_edges(0, 1, 5)});
  for (std::size_t c = 0; c < g.size(); c += 11) {
    CHECK(g.locate(g.cell_centre_cartesian(c)) == c);
    const auto lo = g.cell_lo(c), hi = g.cell_hi(c);
    for (int a3 = 0; a3 < 3; ++a3) CHECK(hi[a3] > lo[a3]);
  }
}

TEST_CASE("locate_on_a_uniform_grid_puts_every_edge_in_the_upper_cell_despite_rounding") {
  // the all-uniform fast path (a multiply) must agree with the edges: a point on an interior
  // edge belongs to the upper cell, one ulp below it to the lower, the top edge to the last cell
  auto g = Grid<Cartesian<3>>::uniform(Cartesian<3>{}, {-0.013, 0.0, 0.1}, {0.017, 0.025, 0.13}, {7, 11, 13});
  int checked = 0;
  for (int a = 0; a < 3; ++a) {
    const auto& e = g.edges(a);
    const int n = static_cast<int>(e.size()) - 1;
    for (int i = 0; i <= n; ++i) {
      auto cell_of = [&](double x) {
        auto p = g.cell_centre(0);
        p[a] = x;
        const auto c = g.locate_native(p);
        return c == Grid<Cartesian<3>>::npos ? -1 : static_cast<int>(g.unravel(c)[a]);
      };
      CHECK(cell_of(e[i]) == std::min(i, n - 1));
      CHECK(cell_of(std::nextafter(e[i], -1.0)) == i - 1);  // -1: below the grid
      ++checked;
    }
    auto above = g.cell_centre(0);
    above[a] = std::nextafter(e.back(), 1.0);
    CHECK(g.locate_native(above) == Grid<Cartesian<3>>::npos);
  }
  CHECK(checked == 8 + 12 + 14);
}

TEST_CASE("k_ratio_follows_e3_over_1_plus_e_and_clamps_porosity_with_a_count") {
  // f(e) = e^3/(1+e): n = 0.5 (e = 1) -> 0.5, n0 = 0.4 (e0 = 2/3) -> (8/27)/(5/3) = 8/45
  PorosityLaw law{0.074, 0.4, 0.2, 0.9};
  CHECK(law.conductivity(0.5) / law.k0 == doctest::Approx(0.5 / (8.0 / 45.0)));
  CHECK(law.conductivity(0.4) == doctest::Approx(0.074));
  std::vector<double> n = {0.4, 0.5, 0.05, 0.99, 0.3}, k;
  auto u = conductivity_from_porosity(n, law, k);
  CHECK(u.clamped_low == 1);
  CHECK(u.clamped_high == 1);
  CHECK(u.warning().find("2 cells") != std::string::npos);
  CHECK(k[2] == doctest::Approx(law.conductivity(0.2)));
  CHECK(k[3] == doctest::Approx(law.conductivity(0.9)));
  CHECK(k[1] > k[0]);
  CHECK(k[4] < k[0]);
  n[0] = std::nan("");
  CHECK_THROWS_AS(conductivity_from_porosity(n, law, k), Error);
}

TEST_CASE("pore_length_and_reynolds_reproduce_the_section_5_3_example") {
  // Sec. 5.3: n = 0.4 -> L_pore = 0.7 d; 0.006 m/s, d = 1.5 mm -> Re = 6.3
  CHECK(pore_length(1.0, 0.4) == doctest::Approx(0.704).epsilon(2e-3));
  // the thesis multiplies the fluid velocity 0.006 m/s directly: that is our interstitial speed
  CHECK(pore_reynolds(0.006 * 0.4, 0.4, 1.5e-3) == doctest::Approx(6.3).epsilon(0.01));
  auto g = Grid<Cartesian<2>>::uniform({}, {0, 0}, {0.1, 0.1}, {4, 4});
  Flow<Cartesian<2>> flow(g, 0.074);
  flow.boundary().add_head("bottom", {1, false}, 0.0);
  flow.boundary().add_head("top", {1, true}, 1.0);  // q = 0.74 m/s: far beyond Darcy
  flow.solve_steady();
  auto re = flow.pore_reynolds(1.5e-3);
  CHECK(re.exceeded());
  CHECK(re.cells_above_limit == g.size());
  CHECK(re.max_reynolds == doctest::Approx(pore_reynolds(0.74, 0.4, 1.5e-3)).epsilon(1e-9));
}

TEST_CASE("bad_input_gets_an_error_that_names_it") {
  CHECK_THROWS_WITH_AS(Grid<Polar>::uniform(Polar{}, {0.0, 0.0}, {1.0, 1.0}, {4, 4}),
                       doctest::Contains("inner radius"), Error);
  CHECK_THROWS_WITH_AS(Grid<Cartesian<2>>(Cartesian<2>{}, {std::vector<double>{0, 1, 0.5}, uniform_edges(0, 1, 2)}),
                       doctest::Contains("strictly increasing"), Error);
  auto g = Grid<Cartesian<2>>::uniform({}, {0, 0}, {1, 1}, {4, 4});
  Flow<Cartesian<2>> flow(g);
  CHECK_THROWS_WITH_AS(flow.solve_steady(), doctest::Contains("singular"), Error);
  CHECK_THROWS_WITH_AS(flow.set_porosity(std::vector<double>(3, 0.4)), doctest::Contains("3 values for 16 cells"), Error);
  flow.boundary().add_head("top", {1, true}, 1.0);
  CHECK_THROWS_WITH_AS(flow.boundary().add_head("again", {1, true}, 1.0), doctest::Contains("already belongs"), Error);
  CHECK_THROWS_WITH_AS(flow.boundary().find("nope"), doctest::Contains("nope"), Error);
  CHECK_THROWS_AS(flow.boundary().add_head("none", {0, false}, 1.0, [](const Vec<2>& x) { return x[1] > 5; }), Error);
}
