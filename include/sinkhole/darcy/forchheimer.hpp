#pragma once
// Steady non-Darcy (Forchheimer) flow. Darcy's law holds below a pore Reynolds number of about 10
// (Sec. 5.3); at a defect the flow reaches Re ~ 1e3-1e4 (docs/validation.md), where inertial
// losses add a quadratic term. Ergun's form per cell, in hydraulic-gradient units:
//   |i| = |q| / k + b |q|^2,      b = c_E (1 - n) / (g n^3 d)      (Ergun 1952: c_E = 1.75)
// with k the cell's linear conductivity (the porosity law's k0 f(e)/f(e0), so the slow-flow limit
// is the model's own Darcy law) and d the grain diameter.
// NOT the thesis: its Eq. 5.1 assumes "inertial effects are negligible" throughout. An opt-in
// extension (coupling: DarcyCouplingSettings::forchheimer; scenes: darcy.flow_law).
//
// Solved by Kacanov's fixed point: each pass sets the secant conductivity of every cell,
//   k_s = |q| / |i| = 2 k / (1 + sqrt(1 + 4 b k^2 |i|)),
// from the head gradient of the last pass, and solves the linear problem again. k_s falls and
// k_s |i| rises with |i| (a monotone flux law), the condition under which Kacanov's iteration
// converges; here it gains about a factor 2 per pass (docs/accuracy-cost.md).
// Anisotropic cells: each axis' k_a gets its own secant value for the same |i|.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../core/constants.hpp"
#include "../core/error.hpp"
#include "flow.hpp"

namespace sinkhole::darcy {

/// Ergun's inertial coefficient b (s^2/m^2) of |i| = |q|/k + b |q|^2 at porosity n, grain diameter d.
inline double ergun_inertial_coefficient(double porosity, double grain_diameter, double c_ergun = 1.75,
                                         double g = constants::gravity) {
  require(porosity > 0.0 && porosity <= 1.0, "ergun_inertial_coefficient: porosity " + std::to_string(porosity) +
                                                 " outside (0, 1]");
  require(grain_diameter > 0.0 && c_ergun >= 0.0, "ergun_inertial_coefficient: need d > 0 and c_E >= 0");
  return c_ergun * (1.0 - porosity) / (g * porosity * porosity * porosity * grain_diameter);
}

/// The secant conductivity |q|/|i| of the Forchheimer law at gradient magnitude |i| (k: linear).
inline double secant_conductivity(double k, double b, double gradient) {
  const double x = 4.0 * b * k * k * gradient;
  // 2k/(1 + sqrt(1 + x)) loses no digits for small x; for x -> 0 it is k
  return 2.0 * k / (1.0 + std::sqrt(1.0 + x));
}

struct ForchheimerOptions {
  double tolerance = 1e-6;     // largest relative change of a cell's secant conductivity in a pass
  int max_passes = 200;
  bool throw_on_failure = true;
};

struct ForchheimerReport {
  int passes = 0;                  // linear solves
  int linear_iterations = 0;       // summed over the passes
  double change = 0.0;             // the last pass's largest relative change of k_s
  bool converged = false;
  double smallest_ratio = 1.0;     // min over cells of k_s / k: how far from Darcy the flow is
  SolveReport last;                // the last linear solve
  std::string summary() const {
    char buf[200];
    std::snprintf(buf, sizeof buf, "Forchheimer: %d passes (%d linear iterations), change %.3g, smallest k_s/k %.3g%s",
                  passes, linear_iterations, change, smallest_ratio, converged ? "" : ", NOT converged");
    return buf;
  }
};

/// Steady Forchheimer flow on `flow`: linear conductivities `k` per axis and cell, inertial
/// coefficients `b` per cell (0: Darcy's law in that cell). Warm-started from the current head;
/// on return the flow's conductivity holds the secant values, so its velocity, gradient and patch
/// outputs are the Forchheimer solution's (k itself is not changed: pass it again next time).
template <class Coord>
ForchheimerReport solve_steady_forchheimer(Flow<Coord>& flow, const std::array<std::vector<double>, Coord::dim>& k,
                                           const std::vector<double>& b, const ForchheimerOptions& opt = {},
                                           const SolverOptions& linear = {}) {
  constexpr int dim = Coord::dim;
  const std::size_t N = flow.size();
  require(b.size() == N, "solve_steady_forchheimer: b has " + std::to_string(b.size()) + " values for " +
                             std::to_string(N) + " cells");
  for (int a = 0; a < dim; ++a)
    require(k[a].size() == N, "solve_steady_forchheimer: conductivity has the wrong number of cells");
  require(opt.tolerance > 0.0 && opt.max_passes >= 1, "solve_steady_forchheimer: need tolerance > 0 and max_passes >= 1");
  for (std::size_t c = 0; c < N; ++c)
    require(b[c] >= 0.0 && std::isfinite(b[c]), "solve_steady_forchheimer: inertial coefficient b of cell " +
                                                    std::to_string(c) + " must be finite and >= 0");
  auto& ks = flow.fields().conductivity;
  std::array<std::vector<double>, dim> q;
  ForchheimerReport rep;
  for (;;) {
    // |i| of the current head (exact for any k_s: the cell's gradient is -q_a / k_s,a)
    flow.cell_velocity_native(q);
    double change = 0.0, ratio = 1.0;
    for (std::size_t c = 0; c < N; ++c) {
      if (b[c] == 0.0) {
        for (int a = 0; a < dim; ++a) ks[a][c] = k[a][c];
        continue;
      }
      double i2 = 0.0;
      for (int a = 0; a < dim; ++a) {
        const double ia = ks[a][c] > 0.0 ? q[a][c] / ks[a][c] : 0.0;
        i2 += ia * ia;
      }
      const double i = std::sqrt(i2);
      for (int a = 0; a < dim; ++a) {
        const double s = secant_conductivity(k[a][c], b[c], i);
        if (ks[a][c] > 0.0) change = std::max(change, std::abs(s / ks[a][c] - 1.0));
        if (k[a][c] > 0.0) ratio = std::min(ratio, s / k[a][c]);
        ks[a][c] = s;
      }
    }
    rep.last = flow.solve_steady(linear);
    rep.linear_iterations += rep.last.iterations;
    ++rep.passes;
    rep.change = change;
    rep.smallest_ratio = ratio;
    if (!std::isfinite(change))
      throw Error("solve_steady_forchheimer: the secant conductivity became non-finite in pass " +
                  std::to_string(rep.passes));
    if (change <= opt.tolerance) {
      rep.converged = true;
      return rep;
    }
    if (rep.passes >= opt.max_passes) {
      if (opt.throw_on_failure)
        throw Error("solve_steady_forchheimer: not converged after " + std::to_string(rep.passes) +
                    " passes (largest relative change of the secant conductivity " + std::to_string(change) +
                    ", tolerance " + std::to_string(opt.tolerance) + "); raise max_passes or the tolerance");
      return rep;
    }
  }
}

}  // namespace sinkhole::darcy
