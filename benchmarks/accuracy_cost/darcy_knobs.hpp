#pragma once
// Accuracy-versus-cost sweeps of the Darcy knobs (issue 7, Darcy rows of docs/accuracy-cost.md).
// Each sweep writes one CSV under <out>/<knob>.csv with the columns of the analytical knobs
//   method, knob_value, error, reference, wall_seconds, work_units
// where wall_seconds holds the CPU time of the solving thread (the one-core cost, robust against
// the other jobs of a shared machine; the solvers are single-threaded; a '# wall_seconds: CPU'
// line says so to scripts/plot-accuracy-cost) and a last column wall_clock_seconds the elapsed
// time. Times are the best of up to three repetitions (one for a run above 0.5 s). '#' lines
// state the knob, the error measure, the reference and the observed orders of convergence.
//   darcy_grid_radial   cell size vs the log solution of radial flow (Polar, Axisymmetric)
//   darcy_grid_defect   cell size: drained circle vs its image solution (Eq. 2.1's equivalent
//                       circle, exact), crown slot on an impermeable pipe vs the finest grid and
//                       vs Eq. 2.1 itself (an approximation of that problem)
//   darcy_interval      one 0.01 s coupling interval: explicit Eq. B.1 at its E15 step (cost
//                       projected from a measured time per step, answer from a measured run to
//                       steady state), the conservative explicit step, backward Euler with 1..100
//                       steps, one steady solve
//   darcy_tolerance     solver tolerance for multigrid-CG, multigrid, CG + incomplete Cholesky,
//                       CG + Jacobi: head error; darcy_tolerance_qw: the defect flow Q_w's error
//   darcy_forchheimer   the Forchheimer law's pass tolerance at slot-2d-14T's crown slot, and the
//                       linear (Darcy) law's Q_w against it
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <sinkhole/darcy.hpp>

#include "../darcy_media.hpp"
#include "analytical_knobs.hpp"

namespace sinkhole::accuracy_cost {

namespace darcy_knobs {

using darcy::Flow;
using darcy::Grid;
using darcy::LinearSolver;
using darcy::SolverOptions;
using constants::pi;

struct Timing {
  double wall = 0.0, cpu = 0.0;
};

inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Best wall and CPU time of up to `trials` calls of f (each timed alone; a call above 0.5 s CPU
/// is not repeated).
inline Timing time_best(const std::function<void()>& f, int trials) {
  Timing best{1e300, 1e300};
  for (int i = 0; i < trials && (i == 0 || best.cpu < 0.5); ++i) {
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_seconds();
    f();
    best.cpu = std::min(best.cpu, thread_cpu_seconds() - c0);
    best.wall = std::min(best.wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
  }
  return best;
}

/// The rows of one knob, written at the end so that the '#' lines can carry measured orders.
class Table {
public:
  Table(std::string knob, std::vector<std::string> comments) : knob_(std::move(knob)), comments_(std::move(comments)) {}
  void row(const std::string& method, double knob, double error, double reference, Timing t, double work) {
    char buf[320];
    std::snprintf(buf, sizeof buf, "%s,%.6g,%.6e,%.12g,%.6e,%.6g,%.6e\n", method.c_str(), knob, error, reference, t.cpu,
                  work, t.wall);
    rows_ += buf;
  }
  void comment(std::string c) { comments_.push_back(std::move(c)); }
  std::filesystem::path write(const KnobOptions& opt) const {
    std::filesystem::create_directories(opt.out_dir);
    const auto path = opt.out_dir / (knob_ + ".csv");
    std::ofstream os(path);
    require(static_cast<bool>(os), "accuracy_cost: cannot write " + path.string());
    for (const auto& c : comments_) os << "# " << c << '\n';
    os << "# wall_seconds: CPU seconds of the solving thread per run (one core); wall_clock_seconds: elapsed\n";
    os << "method,knob_value,error,reference,wall_seconds,work_units,wall_clock_seconds\n" << rows_;
    return path;
  }

private:
  std::string knob_;
  std::vector<std::string> comments_;
  std::string rows_;
};

/// Observed orders log2(e_i / e_{i+1}) of a sequence of errors at halved spacing, as text.
inline std::string orders(const std::vector<double>& e) {
  std::string s;
  char buf[32];
  for (std::size_t i = 1; i < e.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.2f", i > 1 ? ", " : "", std::log2(e[i - 1] / e[i]));
    s += buf;
  }
  return s;
}

inline SolverOptions tight(double tol = 1e-12) {
  SolverOptions o;
  o.tolerance = tol;
  o.max_iterations = 20000;
  return o;
}

// ---- knob: grid spacing against the radial log solution ----

/// Radial flow between r1 and r2 (head phi1 inside, phi2 outside): phi = phi1 + dphi ln(r/r1) /
/// ln(r2/r1), Q = 2 pi k dphi / ln(r2/r1) per unit length. Returns {max head error / dphi,
/// |Q/Q_exact - 1|} and the solve time.
template <class Coord>
std::array<double, 2> radial_errors(int nr, Coord coord, std::array<double, 2> lo, std::array<double, 2> hi, int n2,
                                    double per_length, Timing& t, int trials) {
  const double r1 = lo[0], r2 = hi[0], k = 3e-3, phi1 = 0.1, phi2 = 0.6, dphi = phi2 - phi1;
  const auto g = Grid<Coord>::uniform(coord, lo, hi, {nr, n2});
  Flow<Coord> flow(g, k);
  const auto inner = flow.boundary().add_head("inner", {0, false}, phi1);
  flow.boundary().add_head("outer", {0, true}, phi2);
  t = time_best([&] {
    flow.set_head(phi1);
    flow.solve_steady(tight(1e-13));
  }, trials);
  double err = 0.0;
  for (std::size_t c = 0; c < g.size(); ++c) {
    const double r = g.cell_centre(c)[0];
    err = std::max(err, std::abs(flow.head()[c] - (phi1 + dphi * std::log(r / r1) / std::log(r2 / r1))));
  }
  const double Q = 2 * pi * k * dphi / std::log(r2 / r1);
  return {err / dphi, std::abs(flow.patch_outflow(inner) * per_length / Q - 1.0)};
}

inline std::filesystem::path sweep_grid_radial(const KnobOptions& opt) {
  Table tab("darcy_grid_radial",
            {"knob: Darcy grid spacing (knob_value = radial cell size dr, m) for radial flow between two circles",
             "case: Polar quarter annulus r 25..250 mm; Axisymmetric coaxial cylinders r 20..300 mm, height 0.4 m",
             "error: <grid>_head = max |phi - phi_exact| / dphi over the cells; <grid>_flow = |Q / Q_exact - 1|",
             "reference: phi = phi1 + dphi ln(r/r1)/ln(r2/r1), Q = 2 pi k dphi / ln(r2/r1) (exact)",
             "work_units: cells; solver: multigrid-CG to 1e-13"});
  const int trials = opt.quick ? 1 : 3;
  const int n_max = opt.quick ? 128 : 512;
  for (int which = 0; which < 2; ++which) {
    const std::string name = which == 0 ? "polar" : "axisymmetric";
    std::vector<double> eh, eq;
    for (int nr = 8; nr <= n_max; nr *= 2) {
      Timing t;
      const double r1 = which == 0 ? 0.025 : 0.02, r2 = which == 0 ? 0.25 : 0.3;
      const auto e = which == 0 ? radial_errors<Polar>(nr, Polar{}, {r1, 0.0}, {r2, pi / 2}, 3, 4.0, t, trials)
                                : radial_errors<Axisymmetric>(nr, Axisymmetric{}, {r1, 0.0}, {r2, 0.4}, 2, 1.0 / 0.4, t, trials);
      const double dr = (r2 - r1) / nr, cells = nr * (which == 0 ? 3.0 : 2.0);
      tab.row(name + "_head", dr, e[0], 0.5, t, cells);
      tab.row(name + "_flow", dr, e[1], 0.0, t, cells);
      eh.push_back(e[0]);
      eq.push_back(e[1]);
    }
    tab.comment("observed order, " + name + " head: " + orders(eh) + "; flow: " + orders(eq));
  }
  return tab.write(opt);
}

// ---- knob: grid spacing for the pipe defect ----

/// Drained circle of radius r' at depth h below a head boundary (phi = 0 there, -dphi on the
/// circle): exact by images, Q = 2 pi k dphi / arccosh(h/r') per unit length -- the problem that
/// Eq. 2.1's equivalent circle solves. Cells inside the circle are fixed at -dphi, the far
/// boundaries (10 h away) carry the image solution. Returns Q_num.
inline double drained_circle_flow(double cell, double k, double h, double rp, double dphi, Timing& t, int trials,
                                  double& cells) {
  const double a = std::sqrt(h * h - rp * rp), L = 10 * h;
  auto image_head = [&](const Vec<2>& x) {
    return dphi * std::log(std::hypot(x[0], x[1] + a) / std::hypot(x[0], x[1] - a)) / std::acosh(h / rp);
  };
  const Grid<Cartesian<2>> g(Cartesian<2>{}, {darcy::refined_edges(-L, L, -1.5 * rp, 1.5 * rp, cell, 1.1),
                                              darcy::refined_edges(-L, 0.0, -h - 1.5 * rp, -h + 1.5 * rp, cell, 1.1)});
  Flow<Cartesian<2>> flow(g, k);
  flow.boundary().add_head("surface", {1, true}, 0.0);
  for (darcy::Side s : {darcy::Side{0, false}, darcy::Side{0, true}, darcy::Side{1, false}}) {
    auto id = flow.boundary().add_patch("far", darcy::BoundaryKind::head, s, [](const Vec<2>&) { return true; });
    auto& p = flow.boundary().patch(id);
    for (std::size_t i = 0; i < p.cells.size(); ++i) p.base[i] = image_head(g.coord().to_cartesian(g.face_centre(p.cells[i], s)));
  }
  const Vec<2> centre(0.0, -h);
  flow.boundary().fix_cells_where([&](const Vec<2>& x) { return (x - centre).norm() < rp; },
                                  [&](const Vec<2>&) { return -dphi; });
  t = time_best([&] {
    flow.set_head(0.0);
    flow.solve_steady(tight());
  }, trials);
  cells = static_cast<double>(g.size());
  return flow.fixed_inflow();
}

/// Eq. 2.1 (ERRATA E1): q = 2 pi k / arccosh(H/r') [H (r'^2 - a^2)/(r'^2 + a^2) + (h_w - h_s)],
/// H = h_s - r, a = H - sqrt(H^2 - r'^2), r' = D / (2 pi); heights from the pipe centre.
inline double eq_2_1(double k, double r, double D, double h_s, double h_w) {
  const double rp = D / (2 * pi), H = h_s - r, a = H - std::sqrt(H * H - rp * rp);
  return 2 * pi * k / std::acosh(H / rp) * (H * (rp * rp - a * a) / (rp * rp + a * a) + (h_w - h_s));
}

/// The real problem of Eq. 2.1: an impermeable pipe of radius r at the origin with a slot of
/// width D at the crown (cells D-wide within two cell layers of the crown fixed at phi =
/// elevation: pressure zero in the pipe, Sec. 7.3.2), sand surface y = h_s at head h_w, a
/// Cartesian<2> domain 2 m wide and 1 m below the pipe (the set-up of docs/darcy.md).
inline double crown_slot_flow(double cell, double k, double r, double D, double h_s, double h_w, Timing& t, int trials,
                              double& cells) {
  const Grid<Cartesian<2>> g(Cartesian<2>{}, {darcy::refined_edges(-1, 1, -D, D, cell, 1.08),
                                              darcy::refined_edges(-1, h_s, r - D, r + D, cell, 1.08)});
  Flow<Cartesian<2>> flow(g, k);
  std::vector<double> kc(g.size(), k);
  for (std::size_t c = 0; c < g.size(); ++c) {
    const auto x = g.cell_centre_cartesian(c);
    if (x.norm() >= r) continue;
    const bool slot = std::abs(x[0]) < 0.5 * D && x[1] > std::sqrt(r * r - x[0] * x[0]) - 2.0 * cell;
    if (slot) flow.boundary().fix_cell(c, x[1]);
    else kc[c] = 0.0;
  }
  flow.set_conductivity(kc);
  flow.boundary().add_head("surface", {1, true}, h_w);
  t = time_best([&] {
    flow.set_head(h_w);
    flow.solve_steady(tight());
  }, trials);
  cells = static_cast<double>(g.size());
  return flow.fixed_inflow();
}

inline std::filesystem::path sweep_grid_defect(const KnobOptions& opt) {
  Table tab("darcy_grid_defect",
            {"knob: Darcy grid spacing at the defect (knob_value = cell size there, m; graded outwards)",
             "error: |Q/Q_ref - 1| of the flow into the defect (Q_ref per method below)",
             "drained_circle: r' = 10 mm at h = 100 mm below a head boundary, error |Q/Q_images - 1|, reference "
             "Q_images = 2 pi k dphi / arccosh(h/r') (exact; Eq. 2.1's equivalent circle)",
             "crown_slot_*: impermeable pipe r = 25 mm, 6 mm crown slot, h_s = 250 mm, h_w = 450 mm, k = 9.1e-3 m/s "
             "(Run 2D-2_T); _vs_finest: |q/q_finest - 1| (reference q_finest, the finest grid); _vs_eq_2_1: "
             "|q/q_eq21 - 1| (reference Eq. 2.1, an approximation of this problem: the model error)",
             "work_units: cells; solver: multigrid-CG to 1e-12"});
  const int trials = opt.quick ? 1 : 2;
  {
    const double k = 1e-3, h = 0.1, rp = 0.01, dphi = 1.0, Q = 2 * pi * k * dphi / std::acosh(h / rp);
    std::vector<double> e;
    for (int div = 5; div <= (opt.quick ? 20 : 80); div *= 2) {
      Timing t;
      double cells = 0;
      const double q = drained_circle_flow(rp / div, k, h, rp, dphi, t, trials, cells);
      e.push_back(std::abs(q / Q - 1.0));
      tab.row("drained_circle", rp / div, e.back(), Q, t, cells);
    }
    tab.comment("observed order, drained circle Q: " + orders(e));
  }
  {
    const double k = 9.1e-3, r = 0.025, D = 0.006, h_s = 0.25, h_w = 0.45, q21 = eq_2_1(k, r, D, h_s, h_w);
    struct Point {
      double cell, q, cells;
      Timing t;
    };
    std::vector<Point> pts;
    for (int div = 3; div <= (opt.quick ? 24 : 48); div *= 2) {
      Point p{D / div, 0, 0, {}};
      p.q = crown_slot_flow(p.cell, k, r, D, h_s, h_w, p.t, trials, p.cells);
      pts.push_back(p);
    }
    const double q_fine = pts.back().q;
    std::vector<double> diffs;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (i + 1 < pts.size()) tab.row("crown_slot_vs_finest", pts[i].cell, std::abs(pts[i].q / q_fine - 1.0), q_fine, pts[i].t, pts[i].cells);
      tab.row("crown_slot_vs_eq_2_1", pts[i].cell, std::abs(pts[i].q / q21 - 1.0), q21, pts[i].t, pts[i].cells);
      if (i > 0) diffs.push_back(std::abs(pts[i].q - pts[i - 1].q));
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "crown slot: q_finest = %.4e m^2/s, Eq. 2.1 = %.4e m^2/s, ratio %.3f", q_fine, q21,
                  q_fine / q21);
    tab.comment(buf);
    tab.comment("observed order, crown slot (successive differences |q_h - q_h/2|): " + orders(diffs));
  }
  return tab.write(opt);
}

// ---- knob: explicit vs implicit for one coupling interval ----

/// Guo Run 4-like box of side `size`: water head 20 mm above the top, a square orifice (phi =
/// elevation) on the x = 0 wall near the bottom, other walls impermeable.
template <int Dim>
Flow<Cartesian<Dim>> orifice_box(int n, double size, double k0) {
  typename Cartesian<Dim>::Point lo{}, hi{};
  std::array<int, Dim> cells{};
  for (int a = 0; a < Dim; ++a) hi[a] = size, cells[a] = n;
  Flow<Cartesian<Dim>> flow(Grid<Cartesian<Dim>>::uniform({}, lo, hi, cells));
  bench::random_porous_medium(flow, k0);
  flow.boundary().add_head("water", {Dim - 1, true}, size + 0.02);
  flow.boundary().add_defect("orifice", {0, false}, [size](const Vec<Dim>& x) {
    bool in = std::abs(x[Dim - 1] - 0.2 * size) < 0.1 * size;
    if constexpr (Dim == 3) in = in && std::abs(x[1] - 0.5 * size) < 0.1 * size;
    return in;
  });
  flow.set_head(size + 0.02);  // still water at the level of the free surface
  return flow;
}

inline double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

inline std::filesystem::path sweep_interval(const KnobOptions& opt) {
  // Guo Run 4 scale: k0 = 0.025 m/s, n about 0.4, cells of 1.7 mm (Eq. B.2's step is then the
  // thesis's 1e-10 s; the corrected E15 step in 3D is about a third of it).
  const int n = opt.quick ? 16 : 32;
  const double cell = 1.7e-3, size = n * cell, interval = 0.01, k0 = 0.025;
  Table tab("darcy_interval",
            {"knob: Darcy solver for one coupling interval of 0.01 s (knob_value = time step, s)",
             "case: Guo Run 4-like 3D box " + std::to_string(n) + "^3 cells of 1.7 mm, k0 = 0.025 m/s, n 0.35..0.45, "
             "head 20 mm above the top, lateral orifice; start: still water (head = water level everywhere)",
             "error: max |phi - phi_ref| (m) at the end of the interval; reference: finite-volume steady state, "
             "multigrid-CG to 1e-13 (the head relaxes in microseconds, so at 0.01 s it is steady)",
             "explicit_*: wall/cpu seconds and work_units (cell updates) PROJECTED to the interval from a measured "
             "time per step; the answer from a measured run to steady state (change < 1e-13 m per 100 steps)",
             "implicit_transient: backward Euler, 1..100 equal steps, multigrid-CG to 1e-10; steady: one solve "
             "to 1e-10 (work_units: cell updates of the explicit runs, solver iterations x cells otherwise)"});
  const int trials = opt.quick ? 1 : 3;
  const auto start = orifice_box<3>(n, size, k0);
  const double N = static_cast<double>(start.size());
  auto ref = start;
  ref.solve_steady(tight(1e-13));
  const auto& phi_ref = ref.head();
  // explicit: Eq. B.1 and the conservative scheme, each at 0.99 of its own stable step
  for (auto scheme : {darcy::ExplicitScheme::thesis_b1, darcy::ExplicitScheme::conservative}) {
    auto ex = start;
    const double limit = scheme == darcy::ExplicitScheme::thesis_b1
                             ? ex.explicit_step_limit()
                             : ex.step_explicit(1e-300, 1, scheme).stable_limit;  // a null step reports the limit
    ex.set_head(size + 0.02);
    ex.set_time(0.0);
    const double dt = 0.99 * limit;
    const long batch = 100;
    std::vector<double> prev = ex.head();
    long steps = 0;
    double change = 1.0;
    for (long b = 0; b < 100000 && change >= 1e-13; ++b) {
      ex.step_explicit(dt, batch, scheme);
      steps += batch;
      change = max_difference(ex.head(), prev);
      prev = ex.head();
    }
    auto timer = start;
    const Timing per_batch = time_best([&] { timer.step_explicit(dt, batch, scheme); }, trials);
    const double per_interval = interval / dt / batch;
    const std::string method = scheme == darcy::ExplicitScheme::thesis_b1 ? "explicit_b1" : "explicit_conservative";
    tab.row(method, dt, max_difference(ex.head(), phi_ref), 0.0, {per_batch.wall * per_interval, per_batch.cpu * per_interval},
            N * interval / dt);
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "%s: stable step %.3e s (0.99 of it used), %.3e s CPU per step, %.3e steps per interval, steady "
                  "after %ld steps = %.3e s of flow time",
                  method.c_str(), limit, per_batch.cpu / batch, interval / dt, steps, static_cast<double>(steps) * dt);
    tab.comment(buf);
  }
  tab.comment("thesis step 1e-10 s: above the E15 limit on this grid (Eq. B.2 ignores the 3 directions), refused");
  // implicit transient: backward Euler over the interval in m steps
  for (int m : {1, 10, 100}) {
    if (opt.quick && m == 100) continue;
    auto be = start;
    int iterations = 0;
    const Timing t = time_best([&] {
      be = start;
      iterations = 0;
      for (int s = 0; s < m; ++s) iterations += be.step_implicit(interval / m, tight(1e-10)).iterations;
    }, trials);
    tab.row("implicit_transient", interval / m, max_difference(be.head(), phi_ref), 0.0, t, iterations * N);
  }
  // steady: one solve from still water
  {
    auto st = start;
    int iterations = 0;
    const Timing t = time_best([&] {
      st.set_head(size + 0.02);
      iterations = st.solve_steady(tight(1e-10)).iterations;
    }, trials);
    tab.row("steady", interval, max_difference(st.head(), phi_ref), 0.0, t, iterations * N);
  }
  return tab.write(opt);
}

// ---- knob: solver tolerance, CG vs multigrid ----

inline std::vector<std::filesystem::path> sweep_tolerance(const KnobOptions& opt) {
  const int n = opt.quick ? 64 : 256;
  const double size = 0.1, k0 = 0.025;
  const std::string grid = std::to_string(n) + "x" + std::to_string(n);
  const std::string common = "case: Guo Run 4-like 2D box " + grid + " cells (0.1 m), k0 = 0.025 m/s, n 0.35..0.45, "
                             "head 20 mm above the top, lateral orifice; cold start (head 0)";
  Table head("darcy_tolerance",
             {"knob: linear-solver relative residual tolerance (knob_value) for the steady Darcy solve, per solver",
              common, "error: max |phi - phi_ref| (m); reference: multigrid-CG to 1e-13; work_units: iterations",
              "solvers: multigrid_cg (default), multigrid (V-cycles), cg_ichol (Eigen CG + IncompleteCholesky), "
              "cg_jacobi (Eigen CG + diagonal)"});
  Table qw("darcy_tolerance_qw",
           {"knob: linear-solver relative residual tolerance (knob_value) for the steady Darcy solve, per solver",
            common, "error: |Q_w / Q_w,ref - 1|, Q_w the orifice inflow; reference: multigrid-CG to 1e-13; "
                    "work_units: iterations"});
  auto base = orifice_box<2>(n, size, k0);
  auto ref = base;
  ref.set_head(0.0);
  ref.solve_steady(tight(1e-13));
  const double q_ref = ref.defect_inflow();
  const int trials = opt.quick ? 1 : 2;
  for (auto solver : {LinearSolver::multigrid_cg, LinearSolver::multigrid, LinearSolver::cg_ichol, LinearSolver::cg_jacobi}) {
    for (int e = 2; e <= 12; e += opt.quick ? 4 : 2) {
      SolverOptions o = tight(std::pow(10.0, -e));
      o.solver = solver;
      o.max_iterations = 50000;
      o.throw_on_failure = false;
      auto flow = base;
      darcy::SolveReport rep;
      const Timing t = time_best([&] {
        flow.set_head(0.0);
        rep = flow.solve_steady(o);
      }, trials);
      const std::string m = darcy::to_string(solver);
      head.row(m, o.tolerance, max_difference(flow.head(), ref.head()), 0.0, t, rep.iterations);
      qw.row(m, o.tolerance, std::abs(flow.defect_inflow() / q_ref - 1.0), q_ref, t, rep.iterations);
    }
  }
  return {head.write(opt), qw.write(opt)};
}

// ---- knob: the Forchheimer law's pass tolerance, and the flow law itself ----

/// The crown slot of slot-2d-14T (9 mm, pipe r = 25 mm, head 0.45 m on the r = 0.25 m arc, k0 =
/// 0.074 m/s, d = 1.52 mm at n = 0.4) on the Polar grid of test_forchheimer.cpp.
inline Flow<Polar> crown_slot_polar() {
  const double rp = 0.025, slot = 0.009, yc = 0.025, half = 0.5 * slot / rp;
  std::vector<double> th = darcy::refined_edges(0, pi, pi / 2 - half, pi / 2 + half, half / 4, 1.08);
  Flow<Polar> flow(Grid<Polar>(Polar(Vec<2>(0, yc)), {darcy::graded_edges(rp, 0.25, 40, 1.06), th}), 0.074);
  flow.boundary().add_head("surface", {0, true}, 0.45);
  flow.boundary().add_defect("slot", {0, false}, [=](const Vec<2>& x) {
    return std::abs(std::atan2(x[1] - yc, x[0]) - pi / 2) < half;
  });
  return flow;
}

inline std::filesystem::path sweep_forchheimer(const KnobOptions& opt) {
  Table t("darcy_forchheimer",
          {"knob: Forchheimer law, Kacanov pass tolerance, slot-2d-14T's slot",
           "knob_value: largest relative change of a cell's secant conductivity in a pass; the law |i| = |q|/k + "
           "b|q|^2 with Ergun's b (darcy/forchheimer.hpp)",
           "case: slot-2d-14T's crown slot alone: 9 mm, pipe r = 25 mm, head 0.45 m on the r = 0.25 m arc, k0 = "
           "0.074 m/s, d = 1.52 mm, n = 0.4, Polar 40 x 84 cells; warm start from the Darcy head (as an exchange)",
           "error: |Q_w / Q_w,ref - 1|; reference: the Forchheimer law to 1e-12; work_units: linear solves (passes). "
           "Row darcy_law: the linear law's Q_w against the same reference (the model's, not the solver's, error)"});
  auto flow = crown_slot_polar();
  const auto lin = flow.fields().conductivity;
  const std::vector<double> b(flow.size(), darcy::ergun_inertial_coefficient(0.4, 1.52e-3));
  const int trials = opt.quick ? 1 : 3;
  const Timing td = time_best([&] {
    flow.fields().conductivity = lin;
    flow.set_head(0.45);
    flow.solve_steady(tight(1e-10));
  }, trials);
  const auto darcy_head = flow.head();
  const double q_darcy = flow.defect_inflow();
  darcy::ForchheimerOptions strict;
  strict.tolerance = 1e-12;
  strict.max_passes = 1000;
  darcy::solve_steady_forchheimer(flow, lin, b, strict, tight(1e-13));
  const double q_ref = flow.defect_inflow();
  t.row("darcy_law", 0.0, std::abs(q_darcy / q_ref - 1.0), q_ref, td, 1);
  for (int e = 1; e <= 10; e += opt.quick ? 3 : 1) {
    darcy::ForchheimerOptions o;
    o.tolerance = std::pow(10.0, -e);
    o.max_passes = 1000;
    darcy::ForchheimerReport rep;
    const Timing tf = time_best([&] {
      flow.fields().conductivity = lin;
      flow.set_head(darcy_head);
      rep = darcy::solve_steady_forchheimer(flow, lin, b, o, tight(1e-10));
    }, trials);
    t.row("forchheimer", o.tolerance, std::abs(flow.defect_inflow() / q_ref - 1.0), q_ref, tf, rep.passes);
  }
  return t.write(opt);
}

}  // namespace darcy_knobs

/// Runs the Darcy sweeps but the Forchheimer one (its own group, darcy-forchheimer); returns the CSV paths.
inline std::vector<std::filesystem::path> run_darcy_knobs(const KnobOptions& opt) {
  std::vector<std::filesystem::path> out{darcy_knobs::sweep_grid_radial(opt), darcy_knobs::sweep_grid_defect(opt),
                                         darcy_knobs::sweep_interval(opt)};
  for (auto& p : darcy_knobs::sweep_tolerance(opt)) out.push_back(p);
  return out;
}

}  // namespace sinkhole::accuracy_cost
