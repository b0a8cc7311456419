// Reported (not pass/fail) comparisons for docs/darcy.md, with their physical checks:
//  - an impermeable pipe with a slot at the crown against Eq. 2.1 (Guo et al. 2013b's
//    equivalent-circle approximation, ERRATA E1) for D = 3, 6, 9 mm (Table 3.2 geometry);
//  - the head field and flow around a crown defect on the Polar grid (Sec. 7.3.2), written to
//    $SINKHOLE_DARCY_DUMP/ for the figure (scripts/plot-darcy-figures).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sinkhole/darcy.hpp>

using namespace sinkhole;
using namespace sinkhole::darcy;
using constants::pi;

namespace {

const char* dump_dir() { return std::getenv("SINKHOLE_DARCY_DUMP"); }

// Eq. 2.1 (ERRATA E1): q = 2 pi k / arccosh(H / r') [H (r'^2 - a^2) / (r'^2 + a^2) + (h_w - h_s)],
// H = h_s - r, a = H - sqrt(H^2 - r'^2), r' = D / (2 pi); heights from the pipe centre.
double eq_2_1(double k, double r, double D, double h_s, double h_w) {
  const double rp = D / (2 * pi), H = h_s - r, a = H - std::sqrt(H * H - rp * rp);
  return 2 * pi * k / std::acosh(H / rp) * (H * (rp * rp - a * a) / (rp * rp + a * a) + (h_w - h_s));
}

struct SlotResult {
  double q;         // numerical flow into the slot per unit length (m^2/s)
  double balance;   // |sum of boundary flows| / q
  std::size_t cells;
  int iterations;
};

// Cartesian<2> half-width 1 m, bottom 1 m below the pipe centre (a near half-space), pipe of
// radius r at the origin: cells whose centre lies inside the pipe are impermeable (k = 0) except
// the slot, the pipe cells with |x| < D/2 within two cell layers of the crown, fixed at
// phi = elevation (pressure zero in the pipe, Sec. 7.3.2). Surface y = h_s: phi = h_w.
SlotResult slot_flow(double k, double r, double D, double h_s, double h_w, double h_cell) {
  auto g = Grid<Cartesian<2>>(Cartesian<2>{}, {refined_edges(-1, 1, -D, D, h_cell, 1.08),
                                               refined_edges(-1, h_s, r - D, r + D, h_cell, 1.08)});
  Flow<Cartesian<2>> flow(g, k);
  std::vector<double> kc(g.size(), k);
  for (std::size_t c = 0; c < g.size(); ++c) {
    const auto x = g.cell_centre_cartesian(c);
    if (x.norm() >= r) continue;
    const bool slot = std::abs(x[0]) < 0.5 * D && x[1] > std::sqrt(r * r - x[0] * x[0]) - 2.0 * h_cell;
    if (slot) flow.boundary().fix_cell(c, x[1]);
    else kc[c] = 0.0;
  }
  flow.set_conductivity(kc);
  auto top = flow.boundary().add_head("surface", {1, true}, h_w);
  SolverOptions o;
  o.tolerance = 1e-12;
  auto rep = flow.solve_steady(o);
  const double q = flow.fixed_inflow();
  return {q, std::abs(q + flow.patch_outflow(top)) / q, g.size(), rep.iterations};
}

}  // namespace

TEST_CASE("crown_slot_flow_is_reported_against_eq_2_1") {
  const double k = 9.1e-3, r = 0.025, h_s = 0.25, h_w = 0.45;  // medium sand (Eq. 3.4), Table 3.2 Run 2D-2_T
  double previous = 0.0;
  for (double D : {0.003, 0.006, 0.009}) {
    const SlotResult coarse = slot_flow(k, r, D, h_s, h_w, D / 12);
    const SlotResult fine = slot_flow(k, r, D, h_s, h_w, D / 24);
    const double q21 = eq_2_1(k, r, D, h_s, h_w);
    MESSAGE("slot D = " << D * 1e3 << " mm: q_num = " << fine.q << " m^2/s (" << fine.cells << " cells, "
                        << fine.iterations << " MG-CG iterations; D/12 gives " << coarse.q << "), Eq. 2.1 = " << q21
                        << " m^2/s, ratio " << fine.q / q21);
    CHECK(fine.balance < 1e-9);
    CHECK(std::abs(fine.q / coarse.q - 1.0) < 0.05);  // resolved
    CHECK(fine.q > previous);                          // a wider slot drains more
    previous = fine.q;
    if (dump_dir()) {
      std::filesystem::create_directories(dump_dir());
      std::ofstream out(std::string(dump_dir()) + "/darcy_slot_vs_eq_2_1.csv", D == 0.003 ? std::ios::trunc : std::ios::app);
      if (D == 0.003) out << "D_m,q_numerical_m2_s,q_eq_2_1_m2_s,ratio\n";
      out << D << ',' << fine.q << ',' << q21 << ',' << fine.q / q21 << '\n';
    }
  }
}

TEST_CASE("polar_defect_head_field_and_flow_for_the_figure") {
  // Sec. 7.3.2 (Run 2D-14_T): datum = model bottom, pipe r = 25 mm (assumed, ERRATA E3) centred
  // 0.1 m above it, total head 0.45 m on the outer arc r = 0.3 m, k0 = 0.074 m/s, a 9 mm slot
  // at the crown (alpha = 90 deg) with phi = elevation head.
  const double rp = 0.025, yc = 0.1, slot = 0.009, half = 0.5 * slot / rp;
  auto g = Grid<Polar>(Polar(Vec<2>(0, yc)), {graded_edges(rp, 0.3, 48, 1.06),
                                              refined_edges(0, pi, pi / 2 - half, pi / 2 + half, half / 6, 1.06)});
  Flow<Polar> flow(g, 0.074);
  auto top = flow.boundary().add_head("surface", {0, true}, 0.45);
  auto defect = flow.boundary().add_defect("slot", {0, false}, [&](const Vec<2>& x) {
    return std::abs(std::atan2(x[1] - yc, x[0]) - pi / 2) < half;
  });
  SolverOptions o;
  o.tolerance = 1e-12;
  auto rep = flow.solve_steady(o);
  const double Qw = flow.patch_outflow(defect);
  const auto re = flow.pore_reynolds(1.52e-3);
  MESSAGE("polar defect: Q_w = " << Qw << " m^2/s, " << rep.summary() << ", max pore Re " << re.max_reynolds << " ("
                                 << re.cells_above_limit << " cells at Re >= 10)");
  CHECK(Qw > 0);
  CHECK(std::abs(Qw + flow.patch_outflow(top)) < 1e-10 * Qw);
  if (dump_dir()) {
    std::filesystem::create_directories(dump_dir());
    const auto q = flow.cell_velocity();
    // head on the structured grid (one block per theta row, gnuplot pm3d), flow vectors subsampled
    std::ofstream h(std::string(dump_dir()) + "/darcy_polar_head.dat");
    h << "# x y phi (cell centres, rows of constant theta)\n";
    for (int j = 0; j < g.cells(1); ++j) {
      for (int i = 0; i < g.cells(0); ++i) {
        const auto c = g.index({i, j});
        const auto x = g.cell_centre_cartesian(c);
        h << x[0] << ' ' << x[1] << ' ' << flow.head()[c] << '\n';
      }
      h << '\n';
    }
    std::ofstream v(std::string(dump_dir()) + "/darcy_polar_velocity.dat");
    v << "# x y qx qy |q| (superficial, m/s), one block per theta row\n";
    for (int j = 0; j < g.cells(1); ++j) {
      for (int i = 0; i < g.cells(0); ++i) {
        const auto c = g.index({i, j});
        const auto x = g.cell_centre_cartesian(c);
        v << x[0] << ' ' << x[1] << ' ' << q[c][0] << ' ' << q[c][1] << ' ' << q[c].norm() << '\n';
      }
      v << '\n';
    }
  }
}
