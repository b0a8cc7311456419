// Stability cases 6, 9 and 10 (issue 8) on the Darcy grid (include/sinkhole/darcy/):
//   6  porosity near 0 and near 1: the conductivity stays finite, the clamp is counted;
//   9  conductivity contrast 1e6 across a layer, and 1e-8 m/s clay next to 1e-1 m/s gravel:
//      the steady solve converges, conserves mass, and the head shows no oscillation;
//  10  the explicit scheme (Eq. B.1, ERRATA E15 limit) at 0.99 of its step is stable, at 1.01 it
//      is refused with the limit in the message.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <sinkhole/analytical/drag.hpp>
#include <sinkhole/darcy.hpp>

using namespace sinkhole;
using namespace sinkhole::darcy;

namespace {
using Grid2 = Grid<Cartesian<2>>;

/// A vertical column (x: nx cells, y: ny cells) with the head fixed at bottom and top.
Flow<Cartesian<2>> column(int nx, int ny, double height, const std::vector<double>& k_per_row, double bottom,
                          double top) {
  auto g = Grid2::uniform({}, {0.0, 0.0}, {0.1, height}, {nx, ny});
  Flow<Cartesian<2>> flow(g);
  std::vector<double> k(g.size());
  for (std::size_t c = 0; c < g.size(); ++c) k[c] = k_per_row[static_cast<std::size_t>(g.index_along(c, 1))];
  flow.set_conductivity(k);
  flow.boundary().add_head("bottom", {1, false}, bottom);
  flow.boundary().add_head("top", {1, true}, top);
  return flow;
}

const LinearSolver solvers[] = {LinearSolver::multigrid_cg, LinearSolver::multigrid, LinearSolver::cg_ichol,
                                LinearSolver::cg_jacobi};
}  // namespace

TEST_CASE("porosity_near_0_and_1_gives_finite_conductivity_and_counts_the_clamp") {
  const std::vector<double> n{0.0, 1e-300, 1e-12, 0.05, 0.19, 0.2, 0.4, 0.9, 0.95, 1.0 - 1e-12, 1.0, -0.5, 2.0};
  PorosityLaw law;
  std::vector<double> k;
  const PorosityUpdate u = conductivity_from_porosity(n, law, k);
  REQUIRE(k.size() == n.size());
  for (std::size_t c = 0; c < n.size(); ++c) {
    INFO("n = ", n[c]);
    CHECK(std::isfinite(k[c]));
    CHECK(k[c] > 0.0);
    CHECK(k[c] >= law.conductivity(law.n_min) * (1 - 1e-12));
    CHECK(k[c] <= law.conductivity(law.n_max) * (1 + 1e-12));
  }
  CHECK(u.clamped_low == 6);   // 0, 1e-300, 1e-12, 0.05, 0.19, -0.5
  CHECK(u.clamped_high == 4);  // 0.95, 1 - 1e-12, 1, 2
  CHECK(u.warning().find("10 cells") != std::string::npos);
  // A NaN porosity is an error naming the cell, never a NaN conductivity.
  std::vector<double> with_nan{0.4, std::nan(""), 0.4};
  CHECK_THROWS_WITH_AS(conductivity_from_porosity(with_nan, law, k), doctest::Contains("cell 1"), Error);

  // Through Flow: the counts accumulate across exchanges.
  auto g = Grid2::uniform({}, {0, 0}, {1, 1}, {4, 4});
  Flow<Cartesian<2>> flow(g);
  std::vector<double> field(g.size(), 0.4);
  field[0] = 0.0;
  field[5] = 1.0;
  flow.set_porosity(field);
  CHECK(flow.conductivity_from_porosity(law).clamped() == 2);
  CHECK(flow.conductivity_from_porosity(law).clamped() == 2);
  CHECK(flow.total_clamped_cells() == 4);
  for (const auto& ka : flow.fields().conductivity)
    for (double v : ka) CHECK(std::isfinite(v));

  // The drag closures at the clamped porosities are finite (the coupling feeds them clamped n).
  namespace drag = analytical::drag;
  for (double nc : {law.n_min, law.n_max})
    for (auto cl : {drag::Closure::stokes, drag::Closure::white, drag::Closure::ergun_wen_yu, drag::Closure::gidaspow,
                    drag::Closure::di_felice})
      CHECK(std::isfinite(drag::force(cl, 1.5e-3, nc, 0.01, 1000.0, 1e-3)));
}

TEST_CASE("layer_with_conductivity_contrast_1e6_converges_conserves_mass_without_oscillation") {
  // 1D series resistance: q = (phi_b - phi_t) / sum(L_i / k_i), exact for the FV scheme with
  // harmonic-mean faces when the layer boundaries sit on faces.
  for (const auto& [k_high, k_low] : {std::pair{1e-1, 1e-7}, std::pair{1e-1, 1e-8}, std::pair{1e-8, 1e-1}}) {
    const int ny = 60;
    const double H = 0.6, dy = H / ny;
    std::vector<double> k_row(ny, k_high);
    for (int j = 20; j < 40; ++j) k_row[static_cast<std::size_t>(j)] = k_low;  // the middle third
    for (auto s : solvers) {
      auto flow = column(3, ny, H, k_row, 1.0, 0.0);
      SolverOptions o;
      o.solver = s;
      o.tolerance = 1e-15;  // below the round-off floor: the solver stops at the floor
      o.max_iterations = 20000;
      const SolveReport rep = flow.solve_steady(o);
      INFO(std::string(to_string(s)), " k ", k_high, " / ", k_low, ": ", rep.summary());
      CHECK(rep.converged);
      double resistance = 0.0;
      for (double kr : k_row) resistance += dy / kr;
      const double q_exact = 1.0 / resistance;  // per unit area, upwards-positive out of the top
      const double Q_top = flow.patch_outflow(flow.boundary().find("top"));
      const double Q_bottom = flow.patch_outflow(flow.boundary().find("bottom"));
      CHECK(Q_top == doctest::Approx(q_exact * 0.1).epsilon(1e-6));
      // What enters leaves, to round-off times the contrast (the solver stops at its round-off
      // floor, 1e-14 ||diag x||, which the 1e7 contrast amplifies in the flux).
      const double mass_tol = 1e-13 * (std::max(k_high, k_low) / std::min(k_high, k_low)) * std::abs(Q_top);
      MESSAGE(std::string(to_string(s)), " contrast ", k_high / k_low, ": relative imbalance ", std::abs(Q_top + Q_bottom) / std::abs(Q_top));
      CHECK(std::abs(Q_top + Q_bottom) <= std::max(mass_tol, 1e-12 * std::abs(Q_top)));
      CHECK(std::abs(flow.mass_balance().imbalance()) <= std::max(mass_tol, 1e-12 * std::abs(Q_top)));
      // No oscillation: along every column the head falls monotonically from 1 to 0.
      const auto& phi = flow.head();
      const auto& g = flow.grid();
      for (std::size_t c = 0; c < g.size(); ++c) {
        CHECK(std::isfinite(phi[c]));
        CHECK(phi[c] >= -1e-12);
        CHECK(phi[c] <= 1.0 + 1e-12);
        if (g.index_along(c, 1) + 1 < ny) CHECK(phi[c + g.stride(1)] <= phi[c] + 1e-12);
      }
    }
  }
}

TEST_CASE("clay_lens_in_gravel_2d_obeys_the_maximum_principle_and_conserves_mass") {
  // 1e-8 m/s clay block inside 1e-1 m/s gravel, flow from left to right: every head lies between
  // the boundary heads (no over/undershoot at the jump) and each cell balances.
  auto g = Grid2::uniform({}, {0, 0}, {1.0, 0.5}, {40, 20});
  Flow<Cartesian<2>> flow(g);
  std::vector<double> k(g.size(), 1e-1);
  for (std::size_t c = 0; c < g.size(); ++c) {
    const auto x = g.cell_centre(c);
    if (x[0] > 0.4 && x[0] < 0.6 && x[1] > 0.1 && x[1] < 0.4) k[c] = 1e-8;
  }
  flow.set_conductivity(k);
  flow.boundary().add_head("left", {0, false}, 2.0);
  flow.boundary().add_head("right", {0, true}, 1.0);
  SolverOptions o;
  o.tolerance = 1e-12;
  const SolveReport rep = flow.solve_steady(o);
  INFO(rep.summary());
  CHECK(rep.converged);
  for (double v : flow.head()) {
    CHECK(v >= 1.0 - 1e-10);
    CHECK(v <= 2.0 + 1e-10);
  }
  const double in = -flow.patch_outflow(flow.boundary().find("left"));
  const double out = flow.patch_outflow(flow.boundary().find("right"));
  CHECK(in > 0.0);
  CHECK(out == doctest::Approx(in).epsilon(1e-9));
  // Little flow crosses the clay: its cells' speed is tiny compared with the gravel's.
  const auto q = flow.cell_velocity();
  double clay = 0.0, gravel = 0.0;
  for (std::size_t c = 0; c < g.size(); ++c) (k[c] < 1e-6 ? clay : gravel) = std::max(k[c] < 1e-6 ? clay : gravel, q[c].norm());
  CHECK(clay < 1e-5 * gravel);
}

namespace {
/// Runs `chunks` x `steps` explicit steps at `fraction` of the limit; returns false if the
/// change per chunk ever grew (a growing mode) or a head left [lo, hi] (the maximum principle).
template <class Coord>
bool explicit_run_is_stable(Flow<Coord>& flow, double fraction, int chunks, int steps, double lo, double hi,
                            ExplicitScheme scheme = ExplicitScheme::thesis_b1) {
  const double limit = scheme == ExplicitScheme::thesis_b1
                           ? flow.explicit_step_limit()
                           : flow.step_explicit(1e-300, 1, scheme).stable_limit;
  std::vector<double> before = flow.head();
  double prev_change = std::numeric_limits<double>::infinity();
  for (int chunk = 0; chunk < chunks; ++chunk) {
    flow.step_explicit(fraction * limit, steps, scheme);
    double change = 0.0;
    for (std::size_t c = 0; c < flow.size(); ++c) {
      const double v = flow.head()[c];
      if (!std::isfinite(v) || v < lo - 1e-9 || v > hi + 1e-9) return false;
      change = std::max(change, std::abs(v - before[c]));
    }
    if (change > prev_change * (1 + 1e-6) + 1e-15) return false;
    prev_change = change;
    before = flow.head();
  }
  return true;
}

/// The message of the Error thrown by f, or "" if none.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}
}  // namespace

TEST_CASE("explicit_b1_at_0_99_of_the_e15_step_is_stable_and_at_1_01_refused") {
  // A 2D column with a hump in the initial head, uniform and smoothly varying conductivity: at
  // 0.99 of the E15 limit forward Euler contracts (the change per chunk never grows) and keeps
  // every head within the initial/boundary range; at 1.01 the step is refused quoting the limit.
  for (bool smooth_heterogeneous : {false, true}) {
    std::vector<double> k_row(24);
    for (int j = 0; j < 24; ++j)
      k_row[static_cast<std::size_t>(j)] = smooth_heterogeneous ? 1e-3 * (1.0 + 0.5 * std::sin(0.3 * j)) : 1e-3;
    auto flow = column(8, 24, 0.24, k_row, 1.0, 0.0);
    const auto& g = flow.grid();
    std::vector<double> phi(g.size());
    for (std::size_t c = 0; c < g.size(); ++c) {
      const auto x = g.cell_centre(c);
      phi[c] = 0.5 + 0.4 * std::sin(40.0 * x[0]) * std::sin(13.0 * x[1]);
    }
    flow.set_head(phi);
    const double limit = flow.explicit_step_limit();
    INFO("smooth heterogeneous k: ", smooth_heterogeneous, ", limit ", limit, " s");
    REQUIRE(std::isfinite(limit));
    REQUIRE(limit > 0.0);
    CHECK(explicit_run_is_stable(flow, 0.99, 40, 100, 0.0, 1.0));
    const std::string msg = error_of([&] { flow.step_explicit(1.01 * limit, 1); });
    CHECK(msg.find("exceeds the stable limit") != std::string::npos);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", limit);
    CHECK(msg.find(buf) != std::string::npos);
    CHECK(error_of([&] { flow.step_explicit(limit, 1); }).empty());  // the limit itself is allowed
  }
}

TEST_CASE("explicit_b1_on_a_polar_grid_at_0_99_is_stable_and_at_1_01_refused") {
  // The general (non-uniform, curvilinear) path: a half annulus around a 25 mm pipe, head on the
  // outer arc and on the pipe wall.
  auto g = Grid<Polar>(Polar(Vec<2>(0.0, 0.0)), {graded_edges(0.025, 0.2, 12, 1.15), uniform_edges(0, constants::pi, 16)});
  Flow<Polar> flow(g, 1e-3);
  flow.boundary().add_head("outer", {0, true}, 0.45);
  flow.boundary().add_head("pipe", {0, false}, 0.0);
  std::vector<double> phi(g.size());
  for (std::size_t c = 0; c < g.size(); ++c) phi[c] = 0.2 + 0.1 * std::sin(3.0 * g.index_along(c, 1));
  flow.set_head(phi);
  CHECK(explicit_run_is_stable(flow, 0.99, 30, 100, 0.0, 0.45));
  const double limit = flow.explicit_step_limit();
  CHECK(error_of([&] { flow.step_explicit(1.01 * limit, 1); }).find("exceeds the stable limit") != std::string::npos);
}

TEST_CASE("explicit_b1_is_not_monotone_at_a_conductivity_jump_but_the_conservative_scheme_is") {
  // Eq. B.1's central difference of k (the (k+ - k-)(phi+ - phi-) / (4 dx^2) term) gives a
  // negative neighbour weight where the jump exceeds 4 k: at a 10x jump its steady head
  // overshoots the boundary heads; at a 100x jump it diverges at any step below the E15 limit (0.5
  // diverges as well; here 0.99), and the run ends with an Error, not a silent NaN. The conservative finite-volume
  // scheme (harmonic-mean faces) stays within the boundary heads at 0.99 of its own limit.
  for (double contrast : {10.0, 100.0}) {
    std::vector<double> k_row(24, 1e-3);
    for (int j = 8; j < 16; ++j) k_row[static_cast<std::size_t>(j)] = 1e-3 / contrast;
    auto b1 = column(8, 24, 0.24, k_row, 1.0, 0.0);
    b1.set_head(0.5);
    INFO("contrast ", contrast);
    if (contrast < 50.0) {
      b1.step_explicit(0.99 * b1.explicit_step_limit(), 20000);
      const auto [lo, hi] = std::minmax_element(b1.head().begin(), b1.head().end());
      CHECK((*lo < -0.1 || *hi > 1.1));  // B.1's overshoot at the jump (FV: none, see above)
    } else {
      CHECK(!error_of([&] { b1.step_explicit(0.99 * b1.explicit_step_limit(), 100000); }).empty());
    }
    auto fv = column(8, 24, 0.24, k_row, 1.0, 0.0);
    fv.set_head(0.5);
    CHECK(explicit_run_is_stable(fv, 0.99, 20, 200, 0.0, 1.0, ExplicitScheme::conservative));
  }
}

TEST_CASE("explicit_divergence_is_reported_with_the_step_and_the_cell") {
  // Issue 8: "a NaN or inf anywhere in a run is caught at the next step with the step, the cell
  // and the quantity named": advance_explicit names the first step whose head is non-finite and
  // the first such cell (its indices); the run stops there.
  std::vector<double> k_row(24, 1e-3);
  for (int j = 8; j < 16; ++j) k_row[static_cast<std::size_t>(j)] = 1e-5;
  auto b1 = column(8, 24, 0.24, k_row, 1.0, 0.0);
  b1.set_head(0.5);
  const std::string msg = error_of([&] { b1.step_explicit(0.99 * b1.explicit_step_limit(), 100000); });
  CHECK(msg.find("head") != std::string::npos);
  CHECK(msg.find("cell") != std::string::npos);
  const auto at = msg.find("at step ");
  REQUIRE(at != std::string::npos);
  const long step = std::stol(msg.substr(at + 8));
  INFO(msg);
  CHECK(step > 1);
  CHECK(step <= 100000);
  // caught at that step: one step fewer from the same start leaves every head finite
  auto again = column(8, 24, 0.24, k_row, 1.0, 0.0);
  again.set_head(0.5);
  CHECK(error_of([&] { again.step_explicit(0.99 * again.explicit_step_limit(), step - 1); }).empty());
  CHECK(std::all_of(again.head().begin(), again.head().end(), [](double v) { return std::isfinite(v); }));
}

TEST_CASE("explicit_conservative_scheme_at_0_99_stable_and_1_01_refused") {
  std::vector<double> k_row(24, 1e-3);
  for (int j = 8; j < 16; ++j) k_row[static_cast<std::size_t>(j)] = 1e-6;  // contrast 1e3
  auto flow = column(6, 24, 0.24, k_row, 1.0, 0.0);
  flow.set_head(0.5);
  CHECK(explicit_run_is_stable(flow, 0.99, 20, 200, 0.0, 1.0, ExplicitScheme::conservative));
  const double limit = flow.step_explicit(1e-300, 1, ExplicitScheme::conservative).stable_limit;
  CHECK(error_of([&] { flow.step_explicit(1.01 * limit, 1, ExplicitScheme::conservative); })
            .find("exceeds the stable limit") != std::string::npos);
}
