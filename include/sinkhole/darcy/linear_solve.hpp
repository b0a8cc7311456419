#pragma once
// Linear solvers for the implicit Darcy systems (steady state and backward Euler):
//   multigrid_cg  CG preconditioned by one geometric-multigrid V-cycle (default, fast path)
//   multigrid     stand-alone multigrid V-cycles
//   cg_ichol      Eigen ConjugateGradient + IncompleteCholesky (baseline)
//   cg_jacobi     Eigen ConjugateGradient + diagonal preconditioner
// Convergence: the relative residual ||b - A x||_2 / ||b||_2 over the active (non-fixed) rows,
// reported with the iteration count and the wall time.
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstddef>
#include <string>
#include <vector>

#include "multigrid.hpp"
#include "stencil.hpp"

namespace sinkhole::darcy {

enum class LinearSolver { multigrid_cg, multigrid, cg_ichol, cg_jacobi };

inline const char* to_string(LinearSolver s) {
  switch (s) {
    case LinearSolver::multigrid_cg: return "multigrid_cg";
    case LinearSolver::multigrid: return "multigrid";
    case LinearSolver::cg_ichol: return "cg_ichol";
    case LinearSolver::cg_jacobi: return "cg_jacobi";
  }
  return "?";
}

struct SolverOptions {
  LinearSolver solver = LinearSolver::multigrid_cg;
  double tolerance = 1e-10;   // relative residual
  int max_iterations = 2000;
  int smoothing = 2;          // multigrid sweeps per side of the V-cycle
  bool throw_on_failure = true;
};

struct SolveReport {
  LinearSolver solver = LinearSolver::multigrid_cg;
  double tolerance = 0.0;
  int iterations = 0;
  double initial_residual = 0.0;   // relative, at the warm start
  double relative_residual = 0.0;  // relative, at return
  bool converged = false;
  double seconds = 0.0;            // setup + iterations
  std::size_t unknowns = 0;
  std::string summary() const {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: %d iterations, relative residual %.3g (tolerance %.3g)%s", to_string(solver),
                  iterations, relative_residual, tolerance, converged ? "" : ", NOT converged");
    return buf;
  }
};

namespace detail {
/// The residual norm reachable in floating point: ~1e-14 ||diag * x|| (the size of the terms
/// that cancel in b - A x). A tolerance below it (e.g. when ||b|| is tiny because the heads sit
/// behind a 1e-8 m/s clay) is met once the residual reaches this floor.
template <int Dim>
double roundoff_floor(const StencilSystem<Dim>& s, const std::vector<double>& x) {
  double d = 0.0;
  for (std::size_t c = 0; c < s.size; ++c)
    if (s.active[c]) d += (s.diag[c] * x[c]) * (s.diag[c] * x[c]);
  return 1e-14 * std::sqrt(d);
}

template <int Dim>
double active_dot(const StencilSystem<Dim>& s, const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t c = 0; c < s.size; ++c)
    if (s.active[c]) d += a[c] * b[c];
  return d;
}
}  // namespace detail

/// Solves sys x = sys.rhs in place (x is the warm start). Inactive rows are set exactly.
template <int Dim>
SolveReport solve_linear(const StencilSystem<Dim>& sys, std::vector<double>& x, const SolverOptions& opt = {}) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t N = sys.size;
  require(x.size() == N, "darcy::solve_linear: size mismatch");
  require(opt.tolerance > 0, "darcy::solve_linear: tolerance must be > 0");
  SolveReport rep;
  rep.solver = opt.solver;
  rep.tolerance = opt.tolerance;
  std::size_t unknowns = 0;
  for (std::size_t c = 0; c < N; ++c) {
    if (!sys.active[c]) x[c] = sys.rhs[c] / sys.diag[c];
    else ++unknowns;
  }
  rep.unknowns = unknowns;
  std::vector<double> r(N);
  sys.residual(x.data(), sys.rhs.data(), r.data());
  for (std::size_t c = 0; c < N; ++c)
    if (!sys.active[c]) r[c] = 0.0;
  double bnorm = std::sqrt(detail::active_dot(sys, sys.rhs, sys.rhs));
  if (bnorm == 0.0) bnorm = 1.0;  // homogeneous problem: absolute residual
  double rnorm = std::sqrt(detail::active_dot(sys, r, r));
  rep.initial_residual = rnorm / bnorm;
  double target = std::max(opt.tolerance * bnorm, detail::roundoff_floor(sys, x));

  if (unknowns == 0 || rnorm <= target) {
    rep.converged = true;
    rep.relative_residual = rnorm / bnorm;
  } else if (opt.solver == LinearSolver::multigrid_cg || opt.solver == LinearSolver::multigrid) {
    Multigrid<Dim> mg(sys, typename Multigrid<Dim>::Options{opt.smoothing, 400});
    std::vector<double> z(N), p(N), q(N);
    if (opt.solver == LinearSolver::multigrid) {
      while (rep.iterations < opt.max_iterations && rnorm > target) {
        mg.precondition(r.data(), z.data());
        for (std::size_t c = 0; c < N; ++c)
          if (sys.active[c]) x[c] += z[c];
        sys.residual(x.data(), sys.rhs.data(), r.data());
        for (std::size_t c = 0; c < N; ++c)
          if (!sys.active[c]) r[c] = 0.0;
        rnorm = std::sqrt(detail::active_dot(sys, r, r));
        ++rep.iterations;
        require(std::isfinite(rnorm), "darcy multigrid: the residual became non-finite");
        target = std::max(opt.tolerance * bnorm, detail::roundoff_floor(sys, x));
      }
    } else {
      // PCG; restarted from the true residual if the recursive one drifted below the target
      for (int restart = 0; restart < 4 && rnorm > target && rep.iterations < opt.max_iterations; ++restart) {
        mg.precondition(r.data(), z.data());
        for (std::size_t c = 0; c < N; ++c) z[c] = sys.active[c] ? z[c] : 0.0;
        p = z;
        double rz = detail::active_dot(sys, r, z);
        while (rep.iterations < opt.max_iterations && rnorm > target) {
          sys.apply(p.data(), q.data());
          for (std::size_t c = 0; c < N; ++c)
            if (!sys.active[c]) q[c] = 0.0;
          const double pq = detail::active_dot(sys, p, q);
          require(pq > 0.0 && std::isfinite(pq), "darcy CG: the operator is not positive definite (no head boundary?)");
          const double alpha = rz / pq;
          double rr = 0.0;
          for (std::size_t c = 0; c < N; ++c) {
            if (!sys.active[c]) continue;
            x[c] += alpha * p[c];
            r[c] -= alpha * q[c];
            rr += r[c] * r[c];
          }
          rnorm = std::sqrt(rr);
          ++rep.iterations;
          if (rep.iterations % 8 == 0) target = std::max(opt.tolerance * bnorm, detail::roundoff_floor(sys, x));
          if (rnorm <= target) break;
          mg.precondition(r.data(), z.data());
          const double rz_new = detail::active_dot(sys, r, z);
          const double beta = rz_new / rz;
          rz = rz_new;
          for (std::size_t c = 0; c < N; ++c) p[c] = sys.active[c] ? z[c] + beta * p[c] : 0.0;
        }
        // the true residual
        sys.residual(x.data(), sys.rhs.data(), r.data());
        for (std::size_t c = 0; c < N; ++c)
          if (!sys.active[c]) r[c] = 0.0;
        rnorm = std::sqrt(detail::active_dot(sys, r, r));
        target = std::max(opt.tolerance * bnorm, detail::roundoff_floor(sys, x));
      }
    }
    rep.relative_residual = rnorm / bnorm;
    target = std::max(opt.tolerance * bnorm, detail::roundoff_floor(sys, x));
    rep.converged = rnorm <= 10.0 * target;
  } else {
    // Eigen baseline on the reduced system of active unknowns.
    std::vector<int> map(N, -1);
    std::vector<std::size_t> cells;
    cells.reserve(unknowns);
    for (std::size_t c = 0; c < N; ++c)
      if (sys.active[c]) {
        map[c] = static_cast<int>(cells.size());
        cells.push_back(c);
      }
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(cells.size() * (2 * Dim + 1));
    Eigen::VectorXd b(static_cast<Eigen::Index>(cells.size())), x0(static_cast<Eigen::Index>(cells.size()));
    for (std::size_t u = 0; u < cells.size(); ++u) {
      const std::size_t c = cells[u];
      trip.emplace_back(static_cast<int>(u), static_cast<int>(u), sys.diag[c]);
      double bc = sys.rhs[c];
      for (int a = 0; a < Dim; ++a) {
        const int ia = static_cast<int>((c / sys.stride[a]) % static_cast<std::size_t>(sys.n[a]));
        if (ia + 1 < sys.n[a] && sys.t[a][c] != 0.0) {
          const std::size_t nb = c + sys.stride[a];
          if (map[nb] >= 0) trip.emplace_back(static_cast<int>(u), map[nb], -sys.t[a][c]);
          else bc += sys.t[a][c] * x[nb];
        }
        if (ia > 0 && sys.t[a][c - sys.stride[a]] != 0.0) {
          const std::size_t nb = c - sys.stride[a];
          if (map[nb] >= 0) trip.emplace_back(static_cast<int>(u), map[nb], -sys.t[a][nb]);
          else bc += sys.t[a][nb] * x[nb];
        }
      }
      b[static_cast<Eigen::Index>(u)] = bc;
      x0[static_cast<Eigen::Index>(u)] = x[c];
    }
    Eigen::SparseMatrix<double> A(static_cast<Eigen::Index>(cells.size()), static_cast<Eigen::Index>(cells.size()));
    A.setFromTriplets(trip.begin(), trip.end());
    // Eigen's CG stops on its recursive residual: restart from the solution while our true
    // residual (or the round-off floor) is not met.
    auto run = [&](auto& cg) {
      cg.setTolerance(opt.tolerance);
      cg.setMaxIterations(opt.max_iterations);
      cg.compute(A);
      require(cg.info() == Eigen::Success, "darcy CG: preconditioner set-up failed");
      Eigen::VectorXd sol = x0;
      for (int restart = 0; restart < 4; ++restart) {
        sol = cg.solveWithGuess(b, sol);
        rep.iterations += static_cast<int>(cg.iterations());
        for (std::size_t u = 0; u < cells.size(); ++u) x[cells[u]] = sol[static_cast<Eigen::Index>(u)];
        sys.residual(x.data(), sys.rhs.data(), r.data());
        for (std::size_t c = 0; c < N; ++c)
          if (!sys.active[c]) r[c] = 0.0;
        rnorm = std::sqrt(detail::active_dot(sys, r, r));
        if (rnorm <= std::max(opt.tolerance * bnorm, detail::roundoff_floor(sys, x)) ||
            rep.iterations >= opt.max_iterations)
          break;
      }
    };
    if (opt.solver == LinearSolver::cg_ichol) {
      Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                               Eigen::IncompleteCholesky<double>> cg;
      run(cg);
    } else {
      Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
      run(cg);
    }
    rep.relative_residual = rnorm / bnorm;
    rep.converged = rnorm <= 10.0 * std::max(opt.tolerance * bnorm, detail::roundoff_floor(sys, x));
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!rep.converged && opt.throw_on_failure)
    throw Error("darcy: linear solve did not converge: " + rep.summary());
  return rep;
}

}  // namespace sinkhole::darcy
