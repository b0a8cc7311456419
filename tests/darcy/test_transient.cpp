// Transient Darcy solvers: the explicit scheme of Eq. B.1 with the ERRATA E15 step and backward
// Euler, against Terzaghi's one-dimensional consolidation series (the same diffusion equation
// with D = k / (n beta_f gamma)); the explicit step limit (0.99 stable, 1.01 refused); the
// time-varying head; implicit relaxation to the steady state.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <sinkhole/darcy.hpp>

using namespace sinkhole;
using namespace sinkhole::darcy;
using constants::pi;

namespace {

// Column y in [0, L], impermeable bottom, drained top (phi = 0), initial phi = phi0 everywhere.
// Terzaghi: phi(z, t) = sum_m 2 phi0 / M sin(M z / L) exp(-M^2 D t / L^2), M = pi (2m + 1) / 2,
// with z = L - y the distance from the drained boundary.
double terzaghi(double y, double t, double L, double D, double phi0) {
  const double z = L - y, Tv = D * t / (L * L);
  double s = 0.0;
  for (int m = 0; m < 200; ++m) {
    const double M = pi * (2 * m + 1) / 2;
    s += 2 * phi0 / M * std::sin(M * z / L) * std::exp(-M * M * Tv);
  }
  return s;
}

struct Column {
  static constexpr double L = 1.0, k = 1e-3, n = 0.4, phi0 = 1.0;
  Grid<Cartesian<2>> grid;
  Flow<Cartesian<2>> flow;
  explicit Column(int ny)
      : grid(Grid<Cartesian<2>>::uniform({}, {0, 0}, {4.0, L}, {1, ny})), flow(grid, k, n) {
    flow.boundary().add_head("drained top", {1, true}, 0.0);
    flow.set_head(phi0);
  }
  double D() const { return k / (n * flow.water().compressibility * flow.water().unit_weight); }
  double max_error() const {
    double e = 0;
    for (std::size_t c = 0; c < grid.size(); ++c)
      e = std::max(e, std::abs(flow.head()[c] - terzaghi(grid.cell_centre(c)[1], flow.time(), L, D(), phi0)));
    return e;
  }
};

}  // namespace

TEST_CASE("explicit_b1_consolidation_matches_the_fourier_series") {
  Column col(50);
  const double t_end = 0.2 * Column::L * Column::L / col.D();  // T_v = 0.2 (~0.35 ms with beta_f = 4.4e-10)
  const double limit = col.flow.explicit_step_limit();
  // E15 in this column: n beta gamma / (2 k (1/dy^2 + 1/dx^2)), dx = 4 m (one cell)
  const double dy = Column::L / 50;
  CHECK(limit == doctest::Approx(Column::n * 4.4e-10 * 9810 / (2 * Column::k * (1 / (dy * dy) + 1 / 16.0))));
  const long steps = static_cast<long>(std::ceil(t_end / (0.9 * limit)));
  auto rep = col.flow.step_explicit(t_end / static_cast<double>(steps), steps);
  CHECK(rep.steps == steps);
  CHECK(col.flow.time() == doctest::Approx(t_end));
  const double err = col.max_error();
  MESSAGE("explicit B.1, 50 cells, " << steps << " steps of " << rep.dt << " s: max error " << err << " (phi0 = 1)");
  CHECK(err < 5e-3);
  // the conservative explicit variant gives the same answer on a homogeneous column
  Column col2(50);
  col2.flow.step_explicit(t_end / static_cast<double>(steps), steps, ExplicitScheme::conservative);
  CHECK(col2.max_error() < 5e-3);
}

TEST_CASE("implicit_backward_euler_consolidation_matches_the_fourier_series_at_first_order_in_time") {
  std::vector<double> errs;
  for (int nsteps : {25, 50, 100}) {
    Column col(100);
    const double t_end = 0.2 * Column::L * Column::L / col.D();
    SolverOptions o;
    o.tolerance = 1e-12;
    for (int s = 0; s < nsteps; ++s) col.flow.step_implicit(t_end / nsteps, o);
    CHECK(col.flow.time() == doctest::Approx(t_end));
    errs.push_back(col.max_error());
  }
  MESSAGE("implicit: max errors " << errs[0] << ", " << errs[1] << ", " << errs[2] << " for 25/50/100 steps");
  CHECK(errs[2] < 1e-2);
  CHECK(errs[1] < errs[0]);
  CHECK(errs[2] < errs[1]);
  const double order = std::log2(errs[1] / errs[2]);
  CHECK(order == doctest::Approx(1.0).epsilon(0.15));
  // a step far above the explicit limit is fine for backward Euler (unconditionally stable)
  Column col(40);
  const double big = 1e4 * col.flow.explicit_step_limit();
  for (int s = 0; s < 5; ++s) col.flow.step_implicit(big);
  for (double h : col.flow.head()) {
    CHECK(std::isfinite(h));
    CHECK(h >= -1e-12);
    CHECK(h <= Column::phi0 + 1e-12);
  }
}

TEST_CASE("explicit_step_at_0_99_of_the_e15_limit_is_stable_and_at_1_01_refused") {
  // 2D, dx = dy, random initial head, one head patch: the E15 limit is half Eq. B.2's
  auto g = Grid<Cartesian<2>>::uniform({}, {0, 0}, {0.2, 0.2}, {24, 24});
  Flow<Cartesian<2>> flow(g, 1e-2, 0.35);
  flow.boundary().add_head("top", {1, true}, 0.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> h(g.size());
  for (auto& v : h) v = u(rng);
  flow.set_head(h);
  const double limit = flow.explicit_step_limit();
  const double dx = 0.2 / 24, b2 = 0.35 * 4.4e-10 * 9810 * dx * dx / (2 * 1e-2);  // Eq. B.2 as printed
  CHECK(limit == doctest::Approx(b2 / 2));
  flow.step_explicit(0.99 * limit, 3000);
  double mx = 0;
  for (double v : flow.head()) mx = std::max(mx, std::abs(v));
  CHECK(mx <= 1.0);  // bounded by the initial maximum (positive-coefficient update)
  CHECK(mx < 0.5);   // and decaying
  try {
    flow.step_explicit(1.01 * limit);
    FAIL("a step above the limit was accepted");
  } catch (const Error& e) {
    const std::string msg = e.what();
    CHECK(msg.find("exceeds the stable limit") != std::string::npos);
    CHECK(msg.find("E15") != std::string::npos);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", limit);
    CHECK(msg.find(buf) != std::string::npos);  // quotes the limit
  }
  CHECK_THROWS_AS(flow.step_explicit(b2), Error);  // Eq. B.2's per-direction step is refused in 2D
}

TEST_CASE("explicit_step_limit_applies_to_polar_and_axisymmetric_grids") {
  auto g = Grid<Polar>::uniform(Polar{}, {0.025, 0}, {0.2, pi}, {16, 24});
  Flow<Polar> flow(g, 0.074);
  flow.boundary().add_head("outer", {0, true}, 0.45);
  flow.set_head(0.0);
  const double limit = flow.explicit_step_limit();
  CHECK(limit > 0);
  flow.step_explicit(0.99 * limit, 200);
  for (double v : flow.head()) CHECK((v >= -1e-12 && v <= 0.45 + 1e-12));
  CHECK_THROWS_AS(flow.step_explicit(1.01 * limit), Error);

  auto ga = Grid<Axisymmetric>::uniform(Axisymmetric{}, {0, 0}, {0.1, 0.1}, {10, 10});
  Flow<Axisymmetric> fa(ga, 1e-3);
  fa.boundary().add_head("top", {1, true}, 1.0);
  fa.set_head(0.0);
  fa.step_explicit(0.99 * fa.explicit_step_limit(), 500);
  for (double v : fa.head()) CHECK((std::isfinite(v) && v >= -1e-12 && v <= 1.0 + 1e-12));
}

TEST_CASE("time_varying_head_is_followed_by_the_transient_solvers") {
  // the water level drops linearly: phi_top(t) = 1 - t / T. With a fast column (D L^2 small vs
  // T) the head follows the boundary quasi-statically.
  auto g = Grid<Cartesian<2>>::uniform({}, {0, 0}, {0.1, 0.1}, {1, 10});
  Flow<Cartesian<2>> flow(g, 1e-2, 0.4);
  auto top = flow.boundary().add_head("water", {1, true}, 1.0);
  const double T = 1e-3;
  flow.boundary().set_level_function(top, [T](double t) { return 1.0 - t / T; });
  flow.set_head(1.0);
  for (int s = 0; s < 50; ++s) flow.step_implicit(T / 100);
  CHECK(flow.boundary().patch(top).level == doctest::Approx(0.5));
  for (double v : flow.head()) CHECK(v == doctest::Approx(0.5).epsilon(1e-3));
  // and the explicit solver evaluates the same level
  Flow<Cartesian<2>> fe(g, 1e-2, 0.4);
  auto te = fe.boundary().add_head("water", {1, true}, 1.0);
  fe.boundary().set_level_function(te, [T](double t) { return 1.0 - t / T; });
  fe.set_head(1.0);
  const double dt = 0.9 * fe.explicit_step_limit();
  fe.step_explicit(dt, static_cast<long>(0.5 * T / dt));
  for (double v : fe.head()) CHECK(v == doctest::Approx(1.0 - fe.time() / T).epsilon(2e-3));
}

TEST_CASE("implicit_steps_relax_to_the_steady_solution") {
  auto g = Grid<Polar>(Polar(Vec<2>(0, 0.1)), {graded_edges(0.025, 0.3, 24, 1.08), uniform_edges(0, pi, 36)});
  Flow<Polar> flow(g, 0.074);
  flow.boundary().add_head("surface", {0, true}, 0.45);
  flow.boundary().add_defect("slot", {0, false}, [](const Vec<2>& x) { return std::abs(x[0]) < 0.004; });
  SolverOptions o;
  o.tolerance = 1e-12;
  Flow<Polar> steady = flow;
  steady.solve_steady(o);
  flow.set_head(0.45);
  for (int s = 0; s < 30; ++s) flow.step_implicit(1e-6, o);  // >> the ns relaxation time
  double d = 0;
  for (std::size_t c = 0; c < g.size(); ++c) d = std::max(d, std::abs(flow.head()[c] - steady.head()[c]));
  CHECK(d < 1e-9);
  CHECK(flow.patch_outflow(flow.boundary().find("slot")) ==
        doctest::Approx(steady.patch_outflow(steady.boundary().find("slot"))).epsilon(1e-8));
}

TEST_CASE("precomputed_b1_rows_equal_the_direct_eq_b1_bracket") {
  // the explicit solver's affine rows (ghosts folded in) against the direct evaluation of B.1
  auto g = Grid<Polar>(Polar(Vec<2>(0, 0.1)), {graded_edges(0.025, 0.3, 12, 1.1), uniform_edges(0, pi, 16)});
  Flow<Polar> flow(g, 0.074);
  flow.boundary().add_head("surface", {0, true}, 0.45);
  flow.boundary().add_flux("inflow", {1, false}, 1e-3, [](const Vec<2>&) { return true; });
  flow.boundary().add_defect("slot", {0, false}, [](const Vec<2>& x) { return std::abs(x[0]) < 0.004; });
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto& f = flow.fields();
  for (std::size_t c = 0; c < g.size(); ++c) {
    f.head[c] = u(rng);
    f.conductivity[0][c] = 0.01 + u(rng);
    f.conductivity[1][c] = 0.01 + u(rng);
    f.source[c] = u(rng) - 0.5;
  }
  for (std::size_t c = 0; c < g.size(); ++c) {
    const auto row = detail::b1_row(g, f, flow.boundary(), c);
    const double direct = detail::b1_rate(g, f, flow.boundary(), f.head, c);
    CHECK(detail::b1_row_rate(row, f.head.data()) == doctest::Approx(direct).epsilon(1e-10).scale(std::abs(direct) + 1));
  }
}

namespace {
// A uniform Cartesian box with random k and n, a head on top, a defect on the x = 0 side, two
// fixed cells and a source: every kind of cell the explicit kernels treat differently.
template <int Dim>
Flow<Cartesian<Dim>> random_box(const std::array<int, Dim>& cells) {
  typename Cartesian<Dim>::Point hi{};
  for (int a = 0; a < Dim; ++a) hi[a] = 0.01 * cells[static_cast<std::size_t>(a)];
  Flow<Cartesian<Dim>> flow(Grid<Cartesian<Dim>>::uniform({}, {}, hi, cells), 0.02, 0.4);
  flow.boundary().add_head("water", {Dim - 1, true}, 0.2);
  flow.boundary().add_defect("orifice", {0, false}, [](const Vec<Dim>& x) { return x[Dim - 1] < 0.03; });
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto& f = flow.fields();
  for (std::size_t c = 0; c < flow.size(); ++c) {
    for (int a = 0; a < Dim; ++a) f.conductivity[a][c] = 0.01 + 0.02 * u(rng);
    f.porosity[c] = 0.35 + 0.1 * u(rng);
    f.head[c] = 0.1 + 0.1 * u(rng);
    f.source[c] = c % 7 == 0 ? 1e-3 * (u(rng) - 0.5) : 0.0;
  }
  flow.boundary().fix_cell(flow.size() / 2, 0.05);
  flow.boundary().fix_cell(flow.size() / 3 + 1, 0.15);
  return flow;
}

template <int Dim>
void check_paired_steps_equal_single_steps(const std::array<int, Dim>& cells, long steps) {
  auto paired = random_box<Dim>(cells), single = random_box<Dim>(cells);
  const std::vector<double> start = paired.head();
  const double dt = 0.9 * paired.explicit_step_limit();
  paired.step_explicit(dt, steps);  // two steps per sweep (the last one alone when steps is odd)
  for (long s = 0; s < steps; ++s) single.step_explicit(dt, 1);
  CHECK(paired.time() == single.time());
  std::size_t differ = 0;
  double moved = 0.0;
  for (std::size_t c = 0; c < paired.size(); ++c) {
    differ += paired.head()[c] != single.head()[c];
    moved = std::max(moved, std::abs(paired.head()[c] - start[c]));
  }
  CHECK(differ == 0);
  CHECK(moved > 1e-3);  // the heads did evolve
}
}  // namespace

TEST_CASE("explicit_b1_two_steps_per_sweep_give_the_bits_of_single_steps") {
  // the fused sweep (a wavefront of two steps over the slabs of a uniform Cartesian grid) must
  // reproduce step-by-step Eq. B.1 exactly: boundary rows, fixed cells, sources, odd counts
  check_paired_steps_equal_single_steps<2>({9, 7}, 21);
  check_paired_steps_equal_single_steps<2>({5, 3}, 8);
  check_paired_steps_equal_single_steps<3>({8, 6, 5}, 21);
  check_paired_steps_equal_single_steps<3>({4, 3, 3}, 64);
}
