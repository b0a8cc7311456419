#pragma once
// darcy::Flow<Coord>: the water model of the thesis (Eq. 5.1, Appendix B, the polar form
// Eq. 7.14-7.16) on one grid -- the object the coupling and the scenes use. It owns the grid
// (shared, immutable), the cell fields (SoA), the boundary conditions and the time, and offers
// the three solvers:
//   solve_steady()     quasi-static default (the head relaxes in nanoseconds, DESIGN section 5)
//   step_implicit(dt)  backward Euler, unconditionally stable
//   step_explicit(dt)  Eq. B.1 exactly, refusing dt above the ERRATA E15 limit
// and the outputs (head, Darcy velocity, gradient, patch flows, mass balance, pore Re).
//
// Typical coupling loop:
//   auto grid = darcy::Grid<Polar>(Polar({0, 0.2}), {graded_edges(r_pipe, r_out, 40, 1.08),
//                                                     uniform_edges(0, pi, 90)});
//   darcy::Flow<Polar> flow(grid);
//   auto top = flow.boundary().add_head("water", {0, true}, 0.45);
//   auto defect = flow.boundary().add_defect("slot", {0, false}, [&](Vec<2> x) {...}, datum);
//   every interval: flow.set_porosity(n); flow.conductivity_from_porosity(law);
//                   flow.boundary().set_level(top, h); flow.solve_steady();
//                   flow.cell_velocity(q); flow.head_gradient(i); Q_w = flow.patch_outflow(defect);
#include <array>
#include <chrono>
#include <cstddef>
#include <memory>
#include <vector>

#include "boundary.hpp"
#include "explicit.hpp"
#include "fields.hpp"
#include "grid.hpp"
#include "linear_solve.hpp"
#include "permeability.hpp"
#include "stencil.hpp"
#include "velocity.hpp"

namespace sinkhole::darcy {

template <class Coord>
class Flow {
public:
  static constexpr int dim = Coord::dim;
  static constexpr int space_dim = Coord::space_dim;
  using Vector = Vec<space_dim>;
  using NativeField = std::array<std::vector<double>, dim>;

  explicit Flow(Grid<Coord> grid, double conductivity = 1e-3, double porosity = 0.4)
      : grid_(std::make_shared<const Grid<Coord>>(std::move(grid))),
        fields_(grid_->size(), conductivity, porosity),
        bc_(*grid_) {}

  // ---- geometry ----
  const Grid<Coord>& grid() const { return *grid_; }
  std::size_t size() const { return grid_->size(); }
  /// Cell holding the Cartesian point x, or Grid::npos.
  std::size_t locate(const Vector& x) const { return grid_->locate(x); }

  // ---- fields ----
  Fields<dim>& fields() { return fields_; }
  const Fields<dim>& fields() const { return fields_; }
  const std::vector<double>& head() const { return fields_.head; }
  void set_head(double phi) { std::fill(fields_.head.begin(), fields_.head.end(), phi); }
  void set_head(const std::vector<double>& phi) { assign(fields_.head, phi, "head"); }
  /// Isotropic conductivity (m/s), uniform or per cell.
  void set_conductivity(double k) {
    for (auto& ka : fields_.conductivity) std::fill(ka.begin(), ka.end(), k);
  }
  void set_conductivity(const std::vector<double>& k) {
    for (auto& ka : fields_.conductivity) assign(ka, k, "conductivity");
  }
  /// Conductivity along one native axis (k_x / k_y / k_z, k_r / k_theta, k_r / k_z).
  void set_conductivity(int axis, const std::vector<double>& k) { assign(fields_.conductivity.at(axis), k, "conductivity"); }
  void set_porosity(double n) { std::fill(fields_.porosity.begin(), fields_.porosity.end(), n); }
  void set_porosity(const std::vector<double>& n) { assign(fields_.porosity, n, "porosity"); }
  void set_source(const std::vector<double>& q) { assign(fields_.source, q, "source"); }
  /// k_a = anisotropy[a] * k0 f(e)/f(e0) per cell from the current porosity (Sec. 5.2.3);
  /// porosity outside [n_min, n_max] is clamped and counted (see PorosityUpdate::warning()).
  PorosityUpdate conductivity_from_porosity(const PorosityLaw& law, std::array<double, dim> anisotropy = unit()) {
    PorosityUpdate u = darcy::conductivity_from_porosity(fields_.porosity, law, fields_.conductivity[0]);
    for (int a = dim - 1; a >= 0; --a)
      for (std::size_t c = 0; c < size(); ++c) fields_.conductivity[a][c] = fields_.conductivity[0][c] * anisotropy[a];
    last_clamp_ = u;
    total_clamped_ += u.clamped();
    return u;
  }
  std::size_t total_clamped_cells() const { return total_clamped_; }

  // ---- boundary conditions ----
  BoundaryConditions<Coord>& boundary() { return bc_; }
  const BoundaryConditions<Coord>& boundary() const { return bc_; }

  // ---- water properties and time ----
  WaterProperties& water() { return water_; }
  const WaterProperties& water() const { return water_; }
  double time() const { return time_; }
  void set_time(double t) { time_ = t; }

  // ---- solvers ----
  /// Steady state: div(k grad phi) + Q = 0, warm-started from the current head.
  SolveReport solve_steady(const SolverOptions& opt = {}) {
    require(bc_.any_head(), "darcy::Flow::solve_steady: no prescribed head (head patch, defect or fixed cell): "
                            "the steady problem is singular");
    assemble(*grid_, fields_, bc_, sys_);
    return finish(solve_linear(sys_, fields_.head, opt));
  }
  /// One backward-Euler step: (V n beta_f gamma / dt)(phi' - phi) = div(k grad phi') + Q.
  /// Time-dependent levels are evaluated at the end of the step.
  SolveReport step_implicit(double dt, const SolverOptions& opt = {}) {
    require(dt > 0.0 && std::isfinite(dt), "darcy::Flow::step_implicit: dt must be > 0");
    bc_.update_time(time_ + dt);
    storage_.resize(size());
    for (std::size_t c = 0; c < size(); ++c)
      storage_[c] = grid_->cell_volume(c) * fields_.porosity[c] * water_.compressibility * water_.unit_weight / dt;
    old_head_ = fields_.head;
    assemble(*grid_, fields_, bc_, sys_, &storage_, &old_head_);
    auto rep = finish(solve_linear(sys_, fields_.head, opt));
    time_ += dt;
    return rep;
  }
  /// The ERRATA E15 stable step of Eq. B.1 on the current fields.
  double explicit_step_limit() const { return explicit_stable_step(*grid_, fields_, bc_, water_); }
  /// `steps` explicit steps of Eq. B.1 (or the conservative variant); refuses dt above the limit.
  ExplicitReport step_explicit(double dt, long steps = 1, ExplicitScheme scheme = ExplicitScheme::thesis_b1) {
    auto rep = advance_explicit(*grid_, fields_, bc_, time_, dt, steps, scheme, water_, &explicit_work_);
    time_ = rep.time;
    return rep;
  }
  const SolveReport& last_solve() const { return last_; }
  /// The assembled system of the last implicit solve (for diagnostics and benchmarks).
  const StencilSystem<dim>& system() const { return sys_; }

  // ---- outputs ----
  FaceFlows<dim> face_flows() const { return darcy::face_flows(*grid_, fields_, bc_); }
  /// Superficial (Darcy) velocity q = -k grad(phi) at cell centres, native components.
  void cell_velocity_native(NativeField& q) const { darcy::cell_velocity_native(*grid_, bc_, face_flows(), q); }
  NativeField cell_velocity_native() const {
    NativeField q;
    cell_velocity_native(q);
    return q;
  }
  /// Superficial velocity at cell centres, Cartesian components (Eq. 7.16 for Polar).
  void cell_velocity(std::vector<Vector>& q) const { to_cartesian_vectors(*grid_, cell_velocity_native(), q); }
  std::vector<Vector> cell_velocity() const {
    std::vector<Vector> q;
    cell_velocity(q);
    return q;
  }
  /// Interstitial velocity q / n at cell centres, Cartesian components.
  std::vector<Vector> interstitial_velocity() const {
    auto q = cell_velocity();
    for (std::size_t c = 0; c < size(); ++c) q[c] /= fields_.porosity[c];
    return q;
  }
  /// Head gradient grad(phi) per cell (1/1: dimensionless), native and Cartesian components.
  NativeField head_gradient_native() const {
    NativeField g;
    darcy::head_gradient_native<dim>(fields_, cell_velocity_native(), g);
    return g;
  }
  void head_gradient(std::vector<Vector>& g) const { to_cartesian_vectors(*grid_, head_gradient_native(), g); }
  std::vector<Vector> head_gradient() const {
    std::vector<Vector> g;
    head_gradient(g);
    return g;
  }
  /// Outward flow (m^3/s; per unit depth in 2D) through a boundary patch: Q_w for the defect.
  double patch_outflow(PatchId id) const { return darcy::patch_outflow(*grid_, fields_, bc_, id); }
  /// Sum of the outflows of all defect patches (the water inflow into the pipe, Q_w).
  double defect_inflow() const {
    double s = 0.0;
    for (std::size_t i = 0; i < bc_.patches().size(); ++i)
      if (bc_.patches()[i].defect) s += patch_outflow(static_cast<PatchId>(i));
    return s;
  }
  /// Flow into fixed cells (an internal drained region).
  double fixed_inflow() const { return fixed_cells_inflow(*grid_, fields_, bc_); }
  MassBalance mass_balance() const { return darcy::mass_balance(*grid_, fields_, bc_); }
  /// Largest pore Reynolds number Re = rho (|q|/n) L_pore / mu (Sec. 5.3) and the cells at Re >= 10.
  ReynoldsReport pore_reynolds(double grain_diameter, double limit = 10.0) const {
    require(grain_diameter > 0.0, "pore_reynolds: grain diameter must be > 0");
    ReynoldsReport r;
    r.limit = limit;
    const auto q = cell_velocity();
    for (std::size_t c = 0; c < size(); ++c) {
      const double n = fields_.porosity[c];
      if (!(n > 0.0 && n < 1.0)) continue;
      const double re = darcy::pore_reynolds(q[c].norm(), n, grain_diameter, water_.density, water_.viscosity);
      if (re > r.max_reynolds) {
        r.max_reynolds = re;
        r.cell = c;
      }
      if (re >= limit) ++r.cells_above_limit;
    }
    return r;
  }

private:
  static std::array<double, dim> unit() {
    std::array<double, dim> a{};
    a.fill(1.0);
    return a;
  }
  void assign(std::vector<double>& dst, const std::vector<double>& src, const char* what) {
    require(src.size() == size(), std::string("darcy::Flow: ") + what + " has " + std::to_string(src.size()) +
                                      " values for " + std::to_string(size()) + " cells");
    dst = src;
  }
  SolveReport finish(SolveReport r) {
    last_ = r;
    return r;
  }

  std::shared_ptr<const Grid<Coord>> grid_;
  Fields<dim> fields_;
  BoundaryConditions<Coord> bc_;
  WaterProperties water_;
  double time_ = 0.0;
  StencilSystem<dim> sys_;
  std::vector<double> storage_, old_head_;
  ExplicitWorkspace<dim> explicit_work_;
  SolveReport last_;
  PorosityUpdate last_clamp_;
  std::size_t total_clamped_ = 0;
};

}  // namespace sinkhole::darcy
