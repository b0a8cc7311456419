// Darcy grid against analytical solutions: radial flow (Polar, Axisymmetric) with its observed
// order of convergence, the regular axis, layered media with a 1e6 contrast (finite volume exact;
// Eq. B.1's central differences are not), the drained circle below a head boundary (Eq. 2.1's
// equivalent circle, exact by images), and the steady mass balance around a pipe defect.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <sinkhole/darcy.hpp>

#include <Eigen/Dense>

using namespace sinkhole;
using namespace sinkhole::darcy;
using constants::pi;

namespace {

SolverOptions tight(LinearSolver s = LinearSolver::multigrid_cg) {
  SolverOptions o;
  o.solver = s;
  o.tolerance = 1e-13;
  return o;
}

// Radial flow between r1 and r2: phi = phi1 + (phi2 - phi1) ln(r/r1)/ln(r2/r1),
// Q = 2 pi k (phi2 - phi1)/ln(r2/r1) per unit length (into the inner circle).
struct RadialResult {
  double head_error;  // max over cells
  double q_error;     // relative error of the inner-boundary flow
};

template <class Coord>
RadialResult radial(int nr, Coord coord, std::array<double, 2> lo, std::array<double, 2> hi, int n2,
                    double per_length_scale) {
  const double r1 = lo[0], r2 = hi[0], k = 3e-3, phi1 = 0.1, phi2 = 0.6;
  auto g = Grid<Coord>::uniform(coord, lo, hi, {nr, n2});
  Flow<Coord> flow(g, k);
  auto inner = flow.boundary().add_head("inner", {0, false}, phi1);
  flow.boundary().add_head("outer", {0, true}, phi2);
  flow.solve_steady(tight());
  double err = 0;
  for (std::size_t c = 0; c < g.size(); ++c) {
    const double r = g.cell_centre(c)[0];
    err = std::max(err, std::abs(flow.head()[c] - (phi1 + (phi2 - phi1) * std::log(r / r1) / std::log(r2 / r1))));
  }
  const double Q = 2 * pi * k * (phi2 - phi1) / std::log(r2 / r1);
  const double Qn = flow.patch_outflow(inner) * per_length_scale;  // the flow into the inner circle
  return {err, std::abs(Qn / Q - 1.0)};
}

template <class F>
void check_order(const char* what, F&& run) {
  std::vector<RadialResult> res;
  for (int n : {32, 64, 128, 256}) res.push_back(run(n));
  for (std::size_t i = 1; i < res.size(); ++i) {
    const double order = std::log2(res[i - 1].head_error / res[i].head_error);
    const double qorder = std::log2(res[i - 1].q_error / res[i].q_error);
    MESSAGE(std::string(what) << ": head error " << res[i].head_error << ", observed order " << order << "; Q error "
                 << res[i].q_error << " (order " << qorder << ")");
    CHECK(std::abs(order - 2.0) <= 0.2);
  }
  CHECK(res.back().q_error < 1e-3);
}

}  // namespace

TEST_CASE("radial_flow_polar_converges_at_second_order_to_the_log_solution") {
  // a quarter annulus (impermeable radial sides): the flow of the full circle is 4x
  check_order("Polar", [](int n) {
    return radial<Polar>(n, Polar{}, {0.025, 0.0}, {0.25, pi / 2}, 3, 4.0);
  });
}

TEST_CASE("radial_flow_axisymmetric_coaxial_cylinders_converges_at_second_order") {
  // coaxial cylinders r in [0.02, 0.3], height 0.4 (impermeable top and bottom): Q per unit length
  check_order("Axisymmetric", [](int n) {
    return radial<Axisymmetric>(n, Axisymmetric{}, {0.02, 0.0}, {0.3, 0.4}, 2, 1.0 / 0.4);
  });
}

TEST_CASE("axisymmetric_axis_stays_regular_for_flow_in_z_and_a_sink_on_the_axis") {
  // (1) uniform flow in z over a cylinder r in [0, R]: exact, the axis cells included
  {
    auto g = Grid<Axisymmetric>(Axisymmetric{}, {graded_edges(0, 0.2, 16, 1.15), uniform_edges(0, 0.5, 20)});
    Flow<Axisymmetric> flow(g, 1e-3);
    flow.boundary().add_head("bottom", {1, false}, 0.0);
    auto top = flow.boundary().add_head("top", {1, true}, 1.0);
    flow.solve_steady(tight());
    double err = 0;
    for (std::size_t c = 0; c < g.size(); ++c) err = std::max(err, std::abs(flow.head()[c] - g.cell_centre(c)[1] / 0.5));
    CHECK(err < 1e-12);
    CHECK(-flow.patch_outflow(top) == doctest::Approx(1e-3 * (1.0 / 0.5) * pi * 0.04).epsilon(1e-10));
  }
  // (2) an orifice of radius 5 mm on the axis at the bottom (phi = elevation 0), head 0.3 on top:
  //     the flow converges to the axis; every head is finite and within the boundary values
  //     (maximum principle), and the radial velocity vanishes at the axis face
  {
    auto g = Grid<Axisymmetric>(Axisymmetric{},
                                {refined_edges(0, 0.15, 0, 0.01, 0.0005, 1.12), refined_edges(0, 0.2, 0, 0.01, 0.0005, 1.12)});
    Flow<Axisymmetric> flow(g, 1e-3);
    auto orifice = flow.boundary().add_defect("orifice", {1, false}, [](const Vec<3>& x) { return x[0] < 0.005; });
    auto top = flow.boundary().add_head("top", {1, true}, 0.3);
    auto rep = flow.solve_steady(tight());
    CAPTURE(rep.summary());
    double lo = 1e9, hi = -1e9;
    for (double h : flow.head()) {
      REQUIRE(std::isfinite(h));
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
    CHECK(lo >= -1e-12);
    CHECK(hi <= 0.3 + 1e-12);
    const double Qw = flow.patch_outflow(orifice);
    CHECK(Qw > 0);
    CHECK(flow.patch_outflow(top) == doctest::Approx(-Qw).epsilon(1e-9));
    const auto q = flow.cell_velocity_native();
    const auto flows = flow.face_flows();
    for (std::size_t c : g.boundary_cells({0, false})) {
      CHECK(flows.boundary[0][flow.boundary().face_slot(c, {0, false})] == 0.0);
      CHECK(std::isfinite(q[0][c]));
    }
    // a disc sink of radius a in a half-space: Q = 4 k a dphi (the domain is finite: within 15%)
    CHECK(Qw == doctest::Approx(4 * 1e-3 * 0.005 * 0.3).epsilon(0.15));
  }
}

namespace {
// Steady B.1: the matrix of the central-difference operator on a column (linear in phi).
Eigen::VectorXd b1_steady(const Grid<Cartesian<2>>& g, const Fields<2>& f, const BoundaryConditions<Cartesian<2>>& bc) {
  const auto N = static_cast<Eigen::Index>(g.size());
  Eigen::MatrixXd A(N, N);
  Eigen::VectorXd b(N);
  std::vector<double> phi(g.size(), 0.0);
  Fields<2> ff = f;
  std::fill(ff.source.begin(), ff.source.end(), 0.0);
  for (Eigen::Index c = 0; c < N; ++c) b[c] = -detail::b1_rate(g, ff, bc, phi, static_cast<std::size_t>(c));
  for (Eigen::Index j = 0; j < N; ++j) {
    phi.assign(g.size(), 0.0);
    phi[static_cast<std::size_t>(j)] = 1.0;
    for (Eigen::Index c = 0; c < N; ++c) A(c, j) = detail::b1_rate(g, ff, bc, phi, static_cast<std::size_t>(c)) + b[c];
  }
  return A.partialPivLu().solve(b);
}
}  // namespace

TEST_CASE("two_layers_with_a_1e6_contrast_are_exact_in_finite_volume_and_b1_is_not") {
  // column y in [0, 1]: k = 1e-2 m/s below y = 0.5, 1e-8 above; phi(0) = 0, phi(1) = 1
  const int ny = 40;
  const double k_lo = 1e-2, k_hi = 1e-8;
  auto g = Grid<Cartesian<2>>::uniform({}, {0, 0}, {0.1, 1}, {1, ny});
  Flow<Cartesian<2>> flow(g);
  std::vector<double> k(g.size());
  for (std::size_t c = 0; c < g.size(); ++c) k[c] = g.cell_centre(c)[1] < 0.5 ? k_lo : k_hi;
  flow.set_conductivity(k);
  auto bottom = flow.boundary().add_head("bottom", {1, false}, 0.0);
  auto top = flow.boundary().add_head("top", {1, true}, 1.0);
  const double q = 1.0 / (0.5 / k_lo + 0.5 / k_hi);  // series resistance
  const double phi_i = q * 0.5 / k_lo;               // head at the interface
  auto exact = [&](double y) { return y < 0.5 ? q * y / k_lo : phi_i + q * (y - 0.5) / k_hi; };
  for (auto s : {LinearSolver::multigrid_cg, LinearSolver::multigrid, LinearSolver::cg_ichol}) {
    flow.set_head(0.5);
    auto rep = flow.solve_steady(tight(s));
    CAPTURE(rep.summary());
    MESSAGE("two layers, " << rep.summary());
    double err = 0;
    for (std::size_t c = 0; c < g.size(); ++c) err = std::max(err, std::abs(flow.head()[c] - exact(g.cell_centre(c)[1])));
    CHECK(err < 1e-10);
    CHECK(flow.patch_outflow(bottom) == doctest::Approx(q * 0.1).epsilon(1e-8));
    CHECK(flow.patch_outflow(top) == doctest::Approx(-q * 0.1).epsilon(1e-8));
    for (std::size_t c = 1; c < g.size(); ++c) CHECK(flow.head()[c] >= flow.head()[c - 1]);  // monotone
  }
  // Eq. B.1's central differences of k on the same column
  const Eigen::VectorXd b1 = b1_steady(g, flow.fields(), flow.boundary());
  double err_b1 = 0;
  bool finite = true, monotone = true;
  for (std::size_t c = 0; c < g.size(); ++c) {
    finite = finite && std::isfinite(b1[static_cast<Eigen::Index>(c)]);
    err_b1 = std::max(err_b1, std::abs(b1[static_cast<Eigen::Index>(c)] - exact(g.cell_centre(c)[1])));
    if (c > 0) monotone = monotone && b1[static_cast<Eigen::Index>(c)] >= b1[static_cast<Eigen::Index>(c) - 1];
  }
  MESSAGE("Eq. B.1 central differences, 1e6 contrast, 40 cells: max head error " << err_b1 << " m of a 1 m drop, "
                                                                                   << std::string(monotone ? "monotone" : "NOT monotone (overshoot)"));
  CHECK(finite);
  CHECK(err_b1 > 1e-3);  // B.1 is not exact at the jump (reported in docs/darcy.md)
}

TEST_CASE("clay_next_to_gravel_converges_conserves_mass_and_does_not_oscillate") {
  // 2D box: clay (1e-8 m/s) in the lower 40%, gravel (1e-1 m/s) above, a clay lens in the gravel
  // and a gravel lens in the clay; head 1 on the left, 0 on the right, impermeable top/bottom.
  auto g = Grid<Cartesian<2>>::uniform({}, {0, 0}, {1, 0.5}, {64, 32});
  Flow<Cartesian<2>> flow(g);
  std::vector<double> k(g.size());
  for (std::size_t c = 0; c < g.size(); ++c) {
    const auto x = g.cell_centre(c);
    bool clay = x[1] < 0.2;
    if (std::abs(x[0] - 0.3) < 0.1 && std::abs(x[1] - 0.35) < 0.06) clay = true;
    if (std::abs(x[0] - 0.7) < 0.1 && std::abs(x[1] - 0.1) < 0.05) clay = false;
    k[c] = clay ? 1e-8 : 1e-1;
  }
  flow.set_conductivity(k);
  auto left = flow.boundary().add_head("left", {0, false}, 1.0);
  auto right = flow.boundary().add_head("right", {0, true}, 0.0);
  for (auto s : {LinearSolver::multigrid_cg, LinearSolver::multigrid, LinearSolver::cg_ichol}) {
    flow.set_head(0.0);
    auto rep = flow.solve_steady(tight(s));
    CAPTURE(rep.summary());
    MESSAGE("clay/gravel, " << rep.summary());
    CHECK(rep.converged);
    const double qin = -flow.patch_outflow(left), qout = flow.patch_outflow(right);
    CHECK(qout > 0);
    CHECK(std::abs(qin - qout) <= 1e-10 * qout);
    // no oscillation: the discrete maximum principle -- no free cell is a local extremum
    std::size_t extrema = 0;
    for (std::size_t c = 0; c < g.size(); ++c) {
      double lo = 1e9, hi = -1e9;
      const auto i = g.unravel(c);
      for (int a = 0; a < 2; ++a)
        for (int d : {-1, 1}) {
          auto j = i;
          j[a] += d;
          if (j[a] < 0 || j[a] >= g.cells(a)) continue;
          lo = std::min(lo, flow.head()[g.index(j)]);
          hi = std::max(hi, flow.head()[g.index(j)]);
        }
      if (i[0] == 0) lo = std::min(lo, 1.0), hi = std::max(hi, 1.0);
      if (i[0] == g.cells(0) - 1) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
      if (flow.head()[c] < lo - 1e-12 || flow.head()[c] > hi + 1e-12) ++extrema;
    }
    CHECK(extrema == 0);
  }
}

namespace {
// The drained circle r' at depth h below a head boundary y = 0 (phi = 0 there, phi = -dphi on the
// circle): exact by images, phi = dphi ln(rho1/rho2)/arccosh(h/r'), with the line sink at the
// focus y = -a, a = sqrt(h^2 - r'^2), and its image at y = +a.
struct DrainedCircle {
  double h = 0.1, rp = 0.01, dphi = 1.0;
  double a() const { return std::sqrt(h * h - rp * rp); }
  double head(const Vec<2>& x) const {
    const double r1 = std::hypot(x[0], x[1] + a()), r2 = std::hypot(x[0], x[1] - a());
    return dphi * std::log(r1 / r2) / std::acosh(h / rp);
  }
  double Q(double k) const { return 2 * pi * k * dphi / std::acosh(h / rp); }
};
}  // namespace

TEST_CASE("drained_circle_below_a_head_boundary_matches_the_image_solution_within_2_percent") {
  // Cartesian grid, fine (h_cell = r'/20) around the circle and graded outwards; the cells whose
  // centres lie inside the circle are fixed at phi = -dphi; the top is the head boundary, the far
  // sides and bottom (at 10 h) carry the exact image solution.
  const DrainedCircle dc;
  const double k = 1e-3, L = 10 * dc.h;
  auto g = Grid<Cartesian<2>>(Cartesian<2>{},
                              {refined_edges(-L, L, -1.5 * dc.rp, 1.5 * dc.rp, dc.rp / 20, 1.1),
                               refined_edges(-L, 0.0, -dc.h - 1.5 * dc.rp, -dc.h + 1.5 * dc.rp, dc.rp / 20, 1.1)});
  Flow<Cartesian<2>> flow(g, k);
  flow.boundary().add_head("surface", {1, true}, 0.0);
  for (Side s : {Side{0, false}, Side{0, true}, Side{1, false}}) {
    auto id = flow.boundary().add_patch("far", BoundaryKind::head, s, [](const Vec<2>&) { return true; });
    auto& p = flow.boundary().patch(id);
    for (std::size_t i = 0; i < p.cells.size(); ++i)
      p.base[i] = dc.head(g.coord().to_cartesian(g.face_centre(p.cells[i], s)));
  }
  const Vec<2> centre(0.0, -dc.h);
  const auto fixed = flow.boundary().fix_cells_where([&](const Vec<2>& x) { return (x - centre).norm() < dc.rp; },
                                                     [&](const Vec<2>&) { return -dc.dphi; });
  CHECK(fixed > 1000);
  auto rep = flow.solve_steady(tight());
  CAPTURE(rep.summary());
  const double Qn = flow.fixed_inflow();
  MESSAGE("drained circle h/r' = 10, " << g.cells(0) << " x " << g.cells(1) << " cells: Q_num / Q_images = " << Qn / dc.Q(k)
                                       << " (" << rep.summary() << ")");
  CHECK(Qn == doctest::Approx(dc.Q(k)).epsilon(0.02));
  // and the mass balance of the free cells
  const auto mb = flow.mass_balance();
  CHECK(std::abs(mb.imbalance()) <= 1e-10 * Qn);
}

TEST_CASE("steady_mass_balance_around_a_polar_pipe_defect_closes_to_1e_10") {
  // Sec. 7.3.2 set-up: pipe r = 25 mm centred 0.1 m above the model bottom (datum), sand to r =
  // 0.35 m, total head 0.45 m on the outer arc, the model bottom (theta = 0, pi) impermeable, a
  // 6 mm slot at the crown where phi = elevation head.
  const double rp = 0.025, slot = 0.006, yc = 0.1;
  const double half = 0.5 * slot / rp;  // half-angle of the slot arc
  std::vector<double> th = refined_edges(0, pi, pi / 2 - half, pi / 2 + half, half / 4, 1.08);
  auto g = Grid<Polar>(Polar(Vec<2>(0, yc)), {graded_edges(rp, 0.35, 48, 1.06), th});
  Flow<Polar> flow(g, 0.074);
  auto top = flow.boundary().add_head("surface", {0, true}, 0.45);
  auto defect = flow.boundary().add_defect("slot", {0, false}, [&](const Vec<2>& x) {
    return std::abs(std::atan2(x[1] - yc, x[0]) - pi / 2) < half;
  });
  for (auto s : {LinearSolver::multigrid_cg, LinearSolver::multigrid, LinearSolver::cg_ichol}) {
    flow.set_head(0.45);
    auto rep = flow.solve_steady(tight(s));
    CAPTURE(rep.summary());
    MESSAGE("polar defect, " << rep.summary());
    const double Qw = flow.patch_outflow(defect);
    CHECK(Qw > 0);
    CHECK(flow.defect_inflow() == doctest::Approx(Qw));
    CHECK(std::abs(Qw + flow.patch_outflow(top)) <= 1e-10 * Qw);
    CHECK(std::abs(flow.mass_balance().imbalance()) <= 1e-10 * Qw);
  }
  // the defect head is the elevation of the crown: phi = yc + rp
  const auto& p = flow.boundary().patch(defect);
  for (std::size_t i = 0; i < p.cells.size(); ++i) CHECK(p.value(i) == doctest::Approx(yc + rp).epsilon(1e-3));
  // the velocity points into the slot just above it (q = -k grad phi, ERRATA E22)
  const auto q = flow.cell_velocity();
  const auto c = flow.locate(Vec<2>(0.0, yc + rp + 0.001));
  REQUIRE(c != Grid<Polar>::npos);
  CHECK(q[c][1] < 0.0);
}
