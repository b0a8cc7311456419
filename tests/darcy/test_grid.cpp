#include <doctest/doctest.h>

#include <sinkhole/darcy.hpp>

using namespace sinkhole;
using namespace sinkhole::darcy;

TEST_CASE("column_2d_linear_head_is_exact_to_round_off") {
  auto g = Grid<Cartesian<2>>::uniform({}, {0, 0}, {0.3, 1.0}, {7, 40});
  Flow<Cartesian<2>> flow(g, 2e-3);
  flow.boundary().add_head("bottom", {1, false}, 0.2);
  flow.boundary().add_head("top", {1, true}, 0.7);
  for (auto s : {LinearSolver::multigrid_cg, LinearSolver::multigrid, LinearSolver::cg_ichol, LinearSolver::cg_jacobi}) {
    flow.set_head(0.0);
    SolverOptions o;
    o.solver = s;
    o.tolerance = 1e-14;
    auto rep = flow.solve_steady(o);
    CAPTURE(rep.summary());
    double err = 0;
    for (std::size_t c = 0; c < g.size(); ++c) {
      const double y = g.cell_centre(c)[1];
      err = std::max(err, std::abs(flow.head()[c] - (0.2 + 0.5 * y)));
    }
    CHECK(err < 1e-12);
  }
}
