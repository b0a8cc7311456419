#pragma once
// DarcyCoupling<Coord, Closure>: the fluid–grain coupling of Ch. 5 / Appendix B as one DEM effect.
//
//   darcy::Flow<Coord> flow(grid);                       // the scene sets up the BCs
//   auto top = flow.boundary().add_head("water", {2, true}, 0.05);
//   flow.boundary().add_defect("orifice", {0, false}, select, datum);
//   coupling::DarcyCoupling<Cartesian<3>, coupling::DarcyConsistent>::Settings cs;
//   cs.interval = 0.01;  cs.law = {0.025, 0.4};  cs.top_patch = top;   cs.water = {...};
//   coupling::DarcyCoupling<Cartesian<3>, coupling::DarcyConsistent> fluid(flow, cs);
//   sys.step(gravity, fluid);        // or coupling::advance(sys, fluid, 0.5, gravity, walls...)
//
// The exchange (Fig. B.1), run at the first step and then every `interval` of simulated time (in
// the effect's post_step, so it folds with the other effects at compile time):
//   1. porosity map grains -> cells (PorosityMap: exact overlap, sub-sampled, or the measurement
//      sphere; 2D voidage -> 3D porosity);
//   2. permeability k = k0 f(e)/f(e0), f(e) = e^3/(1+e) per cell (Sec. 5.2.3), n clamped to
//      [law.n_min, law.n_max] and the clamped cells counted;
//   3. the water level drops by the defect outflow of the last interval (Eqs. 3.6/4.8; WaterLevel)
//      and sets the level of the top head patch;
//   4. steady Darcy solve, warm-started from the last head (DESIGN section 5); with
//      Settings::forchheimer > 0 the non-Darcy law of darcy/forchheimer.hpp (not the thesis's);
//   5. cell fields for the drag: interstitial velocity q/n, head gradient, the Darcy-consistent
//      share V_cell / sum V_p; largest pore Re (Sec. 5.3; warning at >= reynolds_limit);
//   6. drag evaluated once on every grain: the NaN guard names a non-finite porosity, head, field
//      or drag with its cell or grain id.
// Between exchanges the fluid fields are frozen; the per-grain force is evaluated in add_force at
// every DEM step from the grain's current cell and velocity (so reordering by the neighbour list
// does not matter): buoyancy (Eq. 5.2, when the grain's centre is below the free surface) + drag
// (the closure, closures.hpp). A grain whose centre is outside the grid feels buoyancy only; one
// in a fixed cell feels the fields of the cell's busiest free neighbour (borrow_fixed_cell_fields).
// Cells cut by a solid (Settings::excluded) measure their porosity over the part outside it;
// sealed / open cells (Settings::sealed, ::open) override the porosity law's conductivity after
// step 2; Q_w (ExchangeReport::defect_flow) is the outflow through the defect patches plus the
// flow into fixed cells (darcy::Flow::fixed_inflow).
//
// Force map cells -> grains (Interpolation): cell_constant (default; the Darcy-consistent closure
// always uses it, which makes its total exact) or linear: the interstitial velocity and porosity
// interpolated multilinearly between cell centres in native coordinates (constant beyond the
// outermost centres). Native vector components are rotated to Cartesian at the grain's position
// (Eq. 7.16 for Polar; the grain's azimuth for Axisymmetric).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "../darcy/flow.hpp"
#include "../darcy/forchheimer.hpp"
#include "../dem/particles.hpp"
#include "buoyancy.hpp"
#include "closures.hpp"
#include "porosity_map.hpp"
#include "water_level.hpp"

namespace sinkhole::coupling {

enum class Interpolation { cell_constant, linear };

template <int GridDim>
struct DarcyCouplingSettings {
  double interval = 0.01;                       // s, coupling interval (Appendix B: 0.01 s)
  darcy::PorosityLaw law{0.025, 0.4};           // k0 (m/s) at n0; clamp [n_min, n_max]
  PorositySettings<GridDim> porosity;           // porosity map method and options
  Interpolation interpolation = Interpolation::cell_constant;
  bool buoyancy = true;                         // Eq. 5.2
  bool pressure_gradient_force = false;         // velocity closures: add V_p gamma_w i (model A)
  double reynolds_limit = 10.0;                 // Darcy valid below (Sec. 5.3)
  double reynolds_diameter = 0.0;               // m, d for L_pore; 0 = mean grain diameter
  darcy::SolverOptions solver{};
  double forchheimer = 0.0;                     // Ergun's inertial constant c_E (1.75) of the non-Darcy law
                                                // |i| = |q|/k + b|q|^2 (darcy/forchheimer.hpp; d = reynolds_diameter);
                                                // 0 = Darcy's law, the thesis's Eq. 5.1
  darcy::ForchheimerOptions forchheimer_options{};
  // Darcy-consistent closure only: Darcy's law on the flux relative to the grain, q - n v_p, so
  // that the fluid damps grain motion: f_p = gamma_w share V_p (i - n v_p / k(n)), k(n) the
  // porosity law's (not a sealed or open cell's factor). At rest it is the bed-at-rest force; a
  // bed sinking through still water settles at v = k (G_s - 1)(1 - n) / n. false: the force of a
  // bed at rest, whatever the grains' speed (the default; the validations').
  bool relative_flux = false;
  darcy::PatchId top_patch = -1;                // head patch that follows the water level (-1: none)
  bool track_water_level = false;               // WaterLevel on (needs top_patch >= 0)
  WaterLevelSettings water{};
  std::vector<std::uint8_t> far_field;          // per cell (or empty): 1 = porosity held at law.n0
                                                // (sand the DEM does not simulate, e.g. beyond a
                                                // bed that fills only part of the grid)
  std::vector<std::uint8_t> sealed;             // per cell (or empty): 1 = impermeable, k = sealed_factor * k0
                                                // in every direction after the porosity law (the
                                                // pipe's wall and interior away from its orifice)
  std::vector<std::uint8_t> open;               // per cell (or empty): 1 = water without sand, k =
                                                // open_factor * k0 (the pipe's interior behind an
                                                // orifice: the face's resistance is the sand
                                                // half-cell's alone, as on a defect patch)
  std::vector<double> excluded;                 // per cell (or empty): volume fraction in [0, 1) the grains
                                                // cannot fill (the pipe in a cell its surface cuts): the
                                                // porosity is measured over the rest, n = 1 - (1 - n_map)/(1 - f)
  // Why not k = 0 and k = inf: with k = 0 the cell's head gradient -q/k is undefined (0/0) and a
  // free cell whose every neighbour is sealed keeps no conductance (the assembler then freezes its
  // head); an infinite k is not finite arithmetic. 1e-12 k0 leaks ~1e-12 of the sand's flow per
  // unit head, far below the solve tolerance; 1e6 k0 makes the pipe half-cell's resistance 1e-6
  // of the sand half-cell's.
  double sealed_factor = 1e-12;
  double open_factor = 1e6;
  std::function<void(const std::string&)> warn; // warnings (default: one line on stderr)

  void validate() const {
    require(std::isfinite(interval) && interval > 0.0, "DarcyCoupling: interval must be > 0, got " + std::to_string(interval));
    law.validate();
    porosity.validate();
    require(reynolds_limit > 0.0, "DarcyCoupling: reynolds_limit must be > 0");
    require(reynolds_diameter >= 0.0, "DarcyCoupling: reynolds_diameter must be >= 0");
    require(forchheimer >= 0.0 && std::isfinite(forchheimer), "DarcyCoupling: forchheimer (Ergun's c_E) must be >= 0");
    require(!(relative_flux && forchheimer > 0.0),
            "DarcyCoupling: relative_flux is Darcy's law on the relative flux; it does not combine with the Forchheimer law");
    if (track_water_level) {
      require(top_patch >= 0, "DarcyCoupling: track_water_level needs top_patch (the head patch of the sand surface)");
      water.validate();
    }
  }
};

/// Seconds spent per phase of one exchange.
struct PhaseTimes {
  double porosity = 0.0, permeability = 0.0, solve = 0.0, fields = 0.0, drag = 0.0;
  double total() const { return porosity + permeability + solve + fields + drag; }
};

/// What one exchange did.
struct ExchangeReport {
  double time = 0.0;               // s
  std::size_t index = 0;           // exchange number (0 = initial)
  double interval = 0.0;           // s since the previous exchange
  double porosity_min = 1.0, porosity_max = 0.0, porosity_mean = 0.0;  // over cells holding solid
  std::size_t clamped_cells = 0;   // porosity clamped by the permeability law
  std::size_t overfull_cells = 0;  // cells with V_solid > V_cell (overlaps)
  std::size_t grains_outside = 0;  // grains whose centre is outside the grid
  darcy::SolveReport solve;        // the (last) linear solve
  int flow_passes = 1;             // linear solves: 1 for Darcy's law, the Kacanov passes for Forchheimer's
  double defect_flow = 0.0;        // Q_w (m^3/s; 2D per m; Axisymmetric: full revolution): defect
                                   // patches' outflow + flow into fixed cells (a drained pipe)
  double water_level = 0.0;        // m (free surface)
  double head_top = 0.0;           // m, total head set on the top patch
  double water_outflow = 0.0;      // m^3 leaving during the interval (Q of the previous solve * dt)
  double water_balance_error = 0.0;  // |outflow - (stored before - stored after)| / outflow
  double max_reynolds = 0.0;       // largest pore Re
  std::size_t max_reynolds_cell = 0;
  std::size_t cells_above_re_limit = 0;
  double max_relaxation_rate = 0.0;  // 1/s, relative_flux: the largest gamma_w share n V_p / (k(n) m_p)
  Vec<3> total_drag = Vec<3>::Zero();      // N, summed over the grains (first Dim components)
  Vec<3> total_buoyancy = Vec<3>::Zero();  // N
  PhaseTimes seconds;
  std::vector<std::string> warnings;
};

template <class Coord, class Closure = DarcyConsistent>
class DarcyCoupling {
  static_assert(DragClosure<Closure>, "DarcyCoupling: Closure must be a closure type of coupling/closures.hpp");

public:
  static constexpr int grid_dim = Coord::dim;
  static constexpr int Dim = Coord::space_dim;
  using VecD = Vec<Dim>;
  using Settings = DarcyCouplingSettings<grid_dim>;
  using Native = typename Coord::Point;
  using Clock = std::chrono::steady_clock;

  DarcyCoupling(darcy::Flow<Coord>& flow, Settings s = {}, Closure closure = {})
      : flow_(&flow), s_(std::move(s)), closure_(closure), map_(flow.grid(), s_.porosity) {
    s_.validate();
    require(!s_.relative_flux || Closure::darcy_consistent,
            std::string("DarcyCoupling: relative_flux needs the Darcy-consistent closure (a velocity closure such as ") +
                Closure::name() + " already acts on the relative velocity)");
    if (s_.track_water_level) {
      level_ = WaterLevel(s_.water);
      require(static_cast<std::size_t>(s_.top_patch) < flow.boundary().patches().size(),
              "DarcyCoupling: top_patch " + std::to_string(s_.top_patch) + " is not a patch of the flow");
    }
    if (!s_.warn) s_.warn = [](const std::string& m) { std::cerr << "warning: " << m << "\n"; };
    const std::size_t N = flow.size();
    require(s_.far_field.empty() || s_.far_field.size() == N,
            "DarcyCoupling: far_field has " + std::to_string(s_.far_field.size()) + " entries for " + std::to_string(N) + " cells");
    require(s_.sealed.empty() || s_.sealed.size() == N,
            "DarcyCoupling: sealed has " + std::to_string(s_.sealed.size()) + " entries for " + std::to_string(N) + " cells");
    require(s_.open.empty() || s_.open.size() == N,
            "DarcyCoupling: open has " + std::to_string(s_.open.size()) + " entries for " + std::to_string(N) + " cells");
    require(s_.sealed_factor > 0.0 && s_.sealed_factor <= 1.0 && s_.open_factor >= 1.0 && std::isfinite(s_.open_factor),
            "DarcyCoupling: need 0 < sealed_factor <= 1 <= open_factor < inf");
    require(s_.excluded.empty() || s_.excluded.size() == N,
            "DarcyCoupling: excluded has " + std::to_string(s_.excluded.size()) + " entries for " + std::to_string(N) + " cells");
    for (std::size_t c = 0; c < s_.excluded.size(); ++c)
      require(s_.excluded[c] >= 0.0 && s_.excluded[c] < 1.0,
              "DarcyCoupling: excluded fraction of cell " + std::to_string(c) + " must lie in [0, 1)");
    for (std::size_t c = 0; c < s_.sealed.size() && c < s_.open.size(); ++c)
      require(!(s_.sealed[c] && s_.open[c]), "DarcyCoupling: cell " + std::to_string(c) + " is both sealed and open");
    n_.assign(N, s_.law.n0);
    share_.assign(N, 0.0);
    for (int a = 0; a < grid_dim; ++a) {
      uf_[a].assign(N, 0.0);
      grad_[a].assign(N, 0.0);
    }
  }

  // ---- DEM effect hooks ----
  /// Runs the initial exchange at the first step; nothing afterwards (the exchange is in post_step).
  template <class S>
  void pre_force(S& s) {
    if (!initialised_) {
      exchange(s.particles(), s.time());
      check_relaxation(s.time_step());
    }
  }
  bool needs_pre_force() const { return !initialised_; }
  /// Exchanges once `interval` of simulated time has passed since the last exchange.
  template <class S>
  void post_step(S& s) {
    if (initialised_ && s.time() >= next_exchange_ - 0.5 * s.time_step()) {
      exchange(s.particles(), s.time());
      check_relaxation(s.time_step());
    }
  }
  /// Buoyancy + drag on grain i (thread-safe; frozen fluid fields).
  void add_force(const dem::Particles<Dim>& p, std::size_t i, VecD& f, dem::Spin<Dim>&) const {
    if (!initialised_) return;
    f += fluid_force(p, i);
  }

  // ---- the exchange ----
  /// Porosity -> k -> water level -> steady solve -> fields -> drag check, at time t.
  const ExchangeReport& exchange(const dem::Particles<Dim>& p, double t) {
    ExchangeReport r;
    r.time = t;
    r.index = exchanges_;
    r.interval = initialised_ ? t - last_time_ : 0.0;
    auto t0 = Clock::now();
    // 1. porosity
    map_.map(p, field_);
    const std::size_t N = flow_->size();
    for (std::size_t c = 0; c < s_.excluded.size(); ++c)
      if (s_.excluded[c] > 0.0) field_.porosity[c] = 1.0 - (1.0 - field_.porosity[c]) / (1.0 - s_.excluded[c]);
    for (std::size_t c = 0; c < s_.far_field.size(); ++c)
      if (s_.far_field[c]) field_.porosity[c] = s_.law.n0;
    double nsum = 0.0;
    std::size_t ncount = 0;
    for (std::size_t c = 0; c < N; ++c) {
      const double n = field_.porosity[c];
      if (!std::isfinite(n))
        throw Error("coupling: porosity of cell " + std::to_string(c) + " at " + cell_text(c) + " is not finite (" +
                    std::to_string(n) + ")");
      if (field_.solid[c] > 0.0) {
        r.porosity_min = std::min(r.porosity_min, n);
        r.porosity_max = std::max(r.porosity_max, n);
        nsum += n;
        ++ncount;
      }
    }
    r.porosity_mean = ncount ? nsum / static_cast<double>(ncount) : 1.0;
    r.overfull_cells = field_.overfull_cells;
    r.grains_outside = field_.grains_outside;
    auto t1 = Clock::now();
    // 2. permeability
    flow_->set_porosity(field_.porosity);
    const auto up = flow_->conductivity_from_porosity(s_.law);
    r.clamped_cells = up.clamped();
    if (!s_.sealed.empty() || !s_.open.empty()) {
      auto& k = flow_->fields().conductivity;
      for (std::size_t c = 0; c < N; ++c) {
        const bool sealed = c < s_.sealed.size() && s_.sealed[c], open = c < s_.open.size() && s_.open[c];
        if (!sealed && !open) continue;
        const double kc = (sealed ? s_.sealed_factor : s_.open_factor) * s_.law.k0;
        for (int a = 0; a < grid_dim; ++a) k[a][c] = kc;
      }
    }
    for (std::size_t c = 0; c < N; ++c) n_[c] = std::clamp(field_.porosity[c], s_.law.n_min, s_.law.n_max);
    auto t2 = Clock::now();
    // 3. water level
    if (s_.track_water_level) {
      const double before = level_.outflow_volume();
      const double stored0 = level_.stored(level_.level(), s_.water.drain_level);
      if (initialised_) level_.advance(last_q_, r.interval, t);
      r.water_outflow = level_.outflow_volume() - before;
      const double drop = stored0 - level_.stored(level_.level(), s_.water.drain_level);
      r.water_balance_error = std::abs(r.water_outflow) > 0.0 ? std::abs(r.water_outflow - drop) / std::abs(r.water_outflow) : 0.0;
      flow_->boundary().set_level(s_.top_patch, level_.head());
      for (std::size_t k = events_seen_; k < level_.events().size(); ++k) events_.push_back(level_.events()[k]);
      events_seen_ = level_.events().size();
    }
    if (s_.top_patch >= 0) r.head_top = flow_->boundary().patch(s_.top_patch).level;
    r.water_level = water_level();
    // 4. solve
    const double d_re = s_.reynolds_diameter > 0.0 ? s_.reynolds_diameter : mean_diameter(p);
    if (s_.forchheimer > 0.0) {
      require(d_re > 0.0, "DarcyCoupling: the Forchheimer law needs a grain diameter (reynolds_diameter or grains)");
      linear_k_ = flow_->fields().conductivity;
      inertial_.resize(N);
      for (std::size_t c = 0; c < N; ++c) {
        const bool pipe = (c < s_.sealed.size() && s_.sealed[c]) || (c < s_.open.size() && s_.open[c]);
        inertial_[c] = pipe ? 0.0 : darcy::ergun_inertial_coefficient(n_[c], d_re, s_.forchheimer);
      }
      const auto fr = darcy::solve_steady_forchheimer(*flow_, linear_k_, inertial_, s_.forchheimer_options, s_.solver);
      r.solve = fr.last;
      r.flow_passes = fr.passes;
    } else {
      r.solve = flow_->solve_steady(s_.solver);
    }
    for (std::size_t c = 0; c < N; ++c)
      if (!std::isfinite(flow_->head()[c]))
        throw Error("coupling: head of cell " + std::to_string(c) + " at " + cell_text(c) + " is not finite after the solve");
    auto t3 = Clock::now();
    // 5. fields
    flow_->cell_velocity_native(q_);
    darcy::head_gradient_native<grid_dim>(flow_->fields(), q_, grad_);
    const auto& wat = flow_->water();
    const auto& bc = flow_->boundary();
    for (std::size_t c = 0; c < N; ++c) {
      if (bc.is_fixed(c)) continue;  // below: fields borrowed from a free neighbour; no pore Re
      double qn = 0.0;
      for (int a = 0; a < grid_dim; ++a) {
        uf_[a][c] = q_[a][c] / n_[c];
        qn += q_[a][c] * q_[a][c];
        if (!std::isfinite(uf_[a][c]) || !std::isfinite(grad_[a][c]))
          throw Error("coupling: non-finite fluid velocity or head gradient in cell " + std::to_string(c) + " at " +
                      cell_text(c));
      }
      const double bulk = map_.bulk_volume(c);
      share_[c] = field_.solid_by_centre[c] > 0.0 ? bulk / field_.solid_by_centre[c] : 1.0 / (1.0 - n_[c]);
      if (d_re > 0.0) {
        const double re = darcy::pore_reynolds(std::sqrt(qn), n_[c], d_re, wat.density, wat.viscosity);
        if (re > r.max_reynolds) {
          r.max_reynolds = re;
          r.max_reynolds_cell = c;
        }
        if (re >= s_.reynolds_limit) ++r.cells_above_re_limit;
      }
    }
    if (bc.any_fixed()) borrow_fixed_cell_fields();
    if constexpr (per_cell_seepage) {  // the drag per unit grain volume, once per exchange, not per grain and step
      seepage_.resize(N);
      for (std::size_t c = 0; c < N; ++c) {
        const double sh = Dim == 3 ? share_[c] : 1.0 / (1.0 - n_[c]);
        seepage_[c] = (-wat.unit_weight * sh) * cartesian(VecD::Zero(), Native{}, cell_vector(grad_, c));
      }
    }
    if (s_.relative_flux) {  // gamma_w share n / k(n) (N s/m^4): the drag per unit grain volume and grain speed
      damp_.resize(N);
      for (std::size_t c = 0; c < N; ++c)
        damp_[c] = wat.unit_weight * (Dim == 3 ? share_[c] : 1.0 / (1.0 - n_[c])) * n_[c] / s_.law.conductivity(n_[c]);
    }
    // Q_w: out through the defect patches plus into fixed cells (a drained pipe on a Cartesian grid)
    r.defect_flow = flow_->defect_inflow() + (bc.any_fixed() ? flow_->fixed_inflow() : 0.0);
    last_q_ = r.defect_flow;
    initialised_ = true;
    auto t4 = Clock::now();
    // 6. drag on every grain (the NaN guard) and totals
    for (std::size_t i = 0; i < p.size(); ++i) {
      const VecD fb = buoyancy(p, i);
      const VecD fd = drag(p, i);
      if (s_.relative_flux && p.inv_mass[i] > 0.0) {
        const std::size_t c = flow_->locate(wrap(p.position[i]));
        if (c != darcy::Grid<Coord>::npos)
          r.max_relaxation_rate = std::max(r.max_relaxation_rate, damp_[c] * dem::sphere_volume(p.radius[i]) * p.inv_mass[i]);
      }
      if (!fd.allFinite() || !fb.allFinite()) {
        std::ostringstream os;
        os << "coupling: non-finite drag on grain id " << p.id[i] << " (storage index " << i << ") in cell "
           << flow_->locate(p.position[i]) << " at t = " << t << " s";
        throw Error(os.str());
      }
      for (int a = 0; a < Dim; ++a) {
        r.total_drag[a] += fd[a];
        r.total_buoyancy[a] += fb[a];
      }
    }
    auto t5 = Clock::now();
    auto sec = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
    r.seconds = {sec(t0, t1), sec(t1, t2), sec(t2, t3), sec(t3, t4), sec(t4, t5)};
    // warnings
    if (up.clamped()) r.warnings.push_back(up.warning());
    if (r.cells_above_re_limit && s_.forchheimer == 0.0) {  // Ergun's law holds there
      char buf[200];
      std::snprintf(buf, sizeof buf, "coupling: pore Reynolds number %.3g >= %.3g in %zu cells (largest in cell %zu) at t = %.4g s: Darcy's law is outside its range (Sec. 5.3)",
                    r.max_reynolds, s_.reynolds_limit, r.cells_above_re_limit, r.max_reynolds_cell, t);
      r.warnings.emplace_back(buf);
    }
    for (const auto& w : r.warnings) s_.warn(w);
    max_re_ = std::max(max_re_, r.max_reynolds);
    total_clamped_ += r.clamped_cells;
    last_time_ = t;
    next_exchange_ = t + s_.interval;
    ++exchanges_;
    last_ = std::move(r);
    return last_;
  }

  // ---- per-grain forces (frozen fields) ----
  /// Buoyancy (Eq. 5.2) on grain i when its centre is below the free surface.
  VecD buoyancy(const dem::Particles<Dim>& p, std::size_t i) const {
    if (!s_.buoyancy || p.inv_mass[i] == 0.0) return VecD::Zero();
    if (p.position[i][Dim - 1] > water_level()) return VecD::Zero();
    const auto& w = flow_->water();
    return buoyancy_force<Dim>(dem::sphere_volume(p.radius[i]), w.density, w.unit_weight / w.density);
  }
  /// Drag (the closure) on grain i; zero outside the grid or for a fixed grain.
  VecD drag(const dem::Particles<Dim>& p, std::size_t i) const {
    if (p.inv_mass[i] == 0.0) return VecD::Zero();
    const VecD x = wrap(p.position[i]);
    const std::size_t c = flow_->locate(x);
    if (c == darcy::Grid<Coord>::npos) return VecD::Zero();
    const auto& w = flow_->water();
    const double vp = dem::sphere_volume(p.radius[i]);
    if constexpr (per_cell_seepage) {
      if (s_.relative_flux) return vp * (seepage_[c] - damp_[c] * p.velocity[i]);
      return vp * seepage_[c];
    }
    const Native xn = native(x);
    if constexpr (Closure::darcy_consistent) {
      const double sh = Dim == 3 ? share_[c] : 1.0 / (1.0 - n_[c]);
      VecD f = (-w.unit_weight * vp * sh) * cartesian(x, xn, cell_vector(grad_, c));
      if (s_.relative_flux) f -= (vp * damp_[c]) * p.velocity[i];
      return f;
    } else {
      double n = n_[c];
      Native u{};
      if (s_.interpolation == Interpolation::linear) interpolate(xn, u, n);
      else u = cell_vector(uf_, c);
      const VecD ur = cartesian(x, xn, u) - p.velocity[i];
      const double d = 2.0 * p.radius[i];
      VecD f = closure_.coefficient(d, n, ur.norm(), w.density, w.viscosity) * ur;
      if (s_.pressure_gradient_force) f += (-w.unit_weight * vp) * cartesian(x, xn, cell_vector(grad_, c));
      return f;
    }
  }
  VecD fluid_force(const dem::Particles<Dim>& p, std::size_t i) const { return buoyancy(p, i) + drag(p, i); }
  /// Sum of the drag over all grains (N).
  VecD total_drag(const dem::Particles<Dim>& p) const {
    VecD s = VecD::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) s += drag(p, i);
    return s;
  }
  /// The seepage force of the cells holding grain centres: gamma_w sum_c (-grad phi)_c V_c (N),
  /// Cartesian at the cell centres (Cartesian grids; for the Darcy-consistent check).
  VecD seepage_force() const {
    VecD s = VecD::Zero();
    const auto& g = flow_->grid();
    for (std::size_t c = 0; c < flow_->size(); ++c) {
      if (field_.solid_by_centre[c] <= 0.0) continue;
      const Native xn = g.cell_centre(c);
      const VecD xc = g.coord().to_cartesian(xn);
      s += (-flow_->water().unit_weight * map_.bulk_volume(c)) * cartesian(xc, xn, cell_vector(grad_, c));
    }
    return s;
  }

  // ---- state ----
  const Settings& settings() const { return s_; }
  darcy::Flow<Coord>& flow() { return *flow_; }
  const darcy::Flow<Coord>& flow() const { return *flow_; }
  const PorosityMap<Coord>& porosity_map() const { return map_; }
  const PorosityField& porosity_field() const { return field_; }
  /// Porosity per cell as used by the closures (clamped to [n_min, n_max]).
  const std::vector<double>& closure_porosity() const { return n_; }
  const ExchangeReport& last_exchange() const { return last_; }
  std::size_t exchanges() const { return exchanges_; }
  bool initialised() const { return initialised_; }
  double next_exchange_time() const { return next_exchange_; }
  double max_reynolds() const { return max_re_; }
  std::size_t total_clamped_cells() const { return total_clamped_; }
  /// Free-surface elevation (m): the tracked level, else the top patch head + datum, else +inf.
  double water_level() const {
    if (s_.track_water_level) return level_.level();
    if (s_.top_patch >= 0) return flow_->boundary().patch(s_.top_patch).level + s_.water.datum;
    return std::numeric_limits<double>::infinity();
  }
  const WaterLevel& water() const { return level_; }
  /// Events so far (`water-below-sand`, `drained`) with their times.
  const std::vector<Event>& events() const { return events_; }
  /// Sets the closure's parameters (e.g. a blend width) -- rarely needed.
  Closure& closure() { return closure_; }
  /// Forces the next step to exchange (e.g. after the scene changed the BCs).
  void request_exchange() { next_exchange_ = -std::numeric_limits<double>::infinity(); }

private:
  darcy::Flow<Coord>* flow_;
  Settings s_;
  Closure closure_;
  PorosityMap<Coord> map_;
  PorosityField field_;
  std::vector<double> n_, share_;
  // Darcy-consistent drag on a Cartesian grid: the force per unit grain volume of each cell,
  // -gamma_w * share * grad(phi) (N/m^3), set at each exchange
  static constexpr bool per_cell_seepage = Closure::darcy_consistent && std::is_same_v<Coord, Cartesian<Dim>>;
  std::vector<VecD> seepage_;
  std::vector<double> damp_;  // relative_flux: gamma_w share n / k(n) per cell (N s/m^4)
  std::array<std::vector<double>, grid_dim> q_, uf_, grad_, linear_k_;
  std::vector<double> inertial_;  // Forchheimer's b per cell
  WaterLevel level_;
  std::vector<Event> events_;
  std::size_t events_seen_ = 0;
  ExchangeReport last_;
  bool initialised_ = false;
  double last_time_ = 0.0, next_exchange_ = 0.0, last_q_ = 0.0, max_re_ = 0.0;
  std::size_t exchanges_ = 0, total_clamped_ = 0;

  static double mean_diameter(const dem::Particles<Dim>& p) {
    if (p.empty()) return 0.0;
    double s = 0.0;
    for (double r : p.radius) s += 2.0 * r;
    return s / static_cast<double>(p.size());
  }

  // The explicit kick damps a grain at rate lambda = gamma_w share n V_p / (k m_p); it is stable
  // for lambda dt < 2 and monotone for lambda dt < 1. Past that, a clear error rather than a
  // grain whose speed grows each step.
  void check_relaxation(double dt) const {
    if (!s_.relative_flux || last_.max_relaxation_rate * dt < 1.0) return;
    std::ostringstream os;
    os << "coupling: relative_flux damps grains at up to " << last_.max_relaxation_rate
       << " 1/s (gamma_w share n V_p / (k(n) m_p), largest in the densest cells), so the time step " << dt
       << " s is past 1/lambda = " << 1.0 / last_.max_relaxation_rate << " s: lower the time step, or raise n_min or k0";
    throw Error(os.str());
  }

  // A fixed cell's own fields say nothing about the sand in it (on a Cartesian grid the pipe's
  // staircase cells reach past the pipe's surface into the bed): it takes the interstitial velocity
  // and head gradient of the free face neighbour that exchanges the most water with it, and the
  // share 1/(1 - n) of that neighbour (the seepage force per unit solid volume); with no free
  // neighbour, zero. Grains inside the pipe itself are eroded as they pass the defect
  // (dem/walls/wall.hpp), so they do not linger there.
  void borrow_fixed_cell_fields() {
    const auto& g = flow_->grid();
    const auto& bc = flow_->boundary();
    const auto& phi = flow_->head();
    constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
    for (std::size_t c = 0; c < flow_->size(); ++c) {
      if (!bc.is_fixed(c)) continue;
      std::size_t best = none;
      double fbest = 0.0;
      for (int a = 0; a < grid_dim; ++a) {
        const int i = g.index_along(c, a);
        for (int side = 0; side < 2; ++side) {
          if (side ? i + 1 >= g.cells(a) : i == 0) continue;
          const std::size_t nb = side ? c + g.stride(a) : c - g.stride(a);
          if (bc.is_fixed(nb)) continue;
          const double F = std::abs(darcy::face_transmissibility(g, flow_->fields(), std::min(c, nb), a) * (phi[nb] - phi[c]));
          if (best == none || F > fbest) {
            best = nb;
            fbest = F;
          }
        }
      }
      for (int a = 0; a < grid_dim; ++a) {
        uf_[a][c] = best == none ? 0.0 : uf_[a][best];
        grad_[a][c] = best == none ? 0.0 : grad_[a][best];
      }
      share_[c] = best == none ? 0.0 : 1.0 / (1.0 - n_[best]);
    }
  }

  std::string cell_text(std::size_t c) const {
    std::ostringstream os;
    const auto x = flow_->grid().cell_centre_cartesian(c);
    os << "(";
    for (int a = 0; a < Dim; ++a) os << (a ? ", " : "") << x[a];
    os << ") m";
    return os.str();
  }

  VecD wrap(VecD x) const {
    if constexpr (std::is_same_v<Coord, Cartesian<Dim>>) {
      const auto& g = flow_->grid();
      for (int a = 0; a < Dim; ++a)
        if (s_.porosity.periodic[a]) {
          const double lo = g.edges(a).front(), L = g.edges(a).back() - lo;
          x[a] = lo + std::fmod(std::fmod(x[a] - lo, L) + L, L);
        }
    }
    return x;
  }

  Native native(const VecD& x) const {
    Native p = flow_->grid().coord().from_cartesian(x);
    if constexpr (std::is_same_v<Coord, Polar>) {
      const auto& e = flow_->grid().edges(1);
      const double two_pi = 2.0 * constants::pi;
      p[1] = e.front() + std::fmod(std::fmod(p[1] - e.front(), two_pi) + two_pi, two_pi);
    }
    return p;
  }

  static Native cell_vector(const std::array<std::vector<double>, grid_dim>& f, std::size_t c) {
    Native v{};
    for (int a = 0; a < grid_dim; ++a) v[a] = f[a][c];
    return v;
  }

  VecD cartesian(const VecD& x, const Native& xn, const Native& v) const {
    if constexpr (std::is_same_v<Coord, Axisymmetric>) {
      (void)xn;
      return flow_->grid().coord().vector_to_cartesian_at(x, v);
    } else {
      (void)x;
      return flow_->grid().coord().vector_to_cartesian(xn, v);
    }
  }

  // Multilinear interpolation of the interstitial velocity and the porosity between cell centres.
  void interpolate(const Native& xn, Native& u, double& n) const {
    const auto& g = flow_->grid();
    std::array<int, grid_dim> j{};
    std::array<double, grid_dim> w{};
    for (int a = 0; a < grid_dim; ++a) {
      const auto& cc = g.centres(a);
      const int m = static_cast<int>(cc.size());
      if (m == 1 || xn[a] <= cc.front()) { j[a] = 0; w[a] = 0.0; continue; }
      if (xn[a] >= cc.back()) { j[a] = m - 2; w[a] = 1.0; continue; }
      int k = static_cast<int>(std::upper_bound(cc.begin(), cc.end(), xn[a]) - cc.begin()) - 1;
      k = std::clamp(k, 0, m - 2);
      j[a] = k;
      w[a] = (xn[a] - cc[k]) / (cc[k + 1] - cc[k]);
    }
    u = Native{};
    n = 0.0;
    for (int corner = 0; corner < (1 << grid_dim); ++corner) {
      double wt = 1.0;
      typename darcy::Grid<Coord>::Index idx{};
      for (int a = 0; a < grid_dim; ++a) {
        const int bit = (corner >> a) & 1;
        const int m = g.cells(a);
        idx[a] = std::min(j[a] + bit, m - 1);
        wt *= bit ? w[a] : 1.0 - w[a];
      }
      if (wt == 0.0) continue;
      const std::size_t c = g.index(idx);
      for (int a = 0; a < grid_dim; ++a) u[a] += wt * uf_[a][c];
      n += wt * n_[c];
    }
  }
};

/// Runs the DEM with the coupling (and the other effects) until the system's time reaches
/// t_end = time() + duration; the exchanges happen every interval inside.
template <class System, class Coupling, class... Effects>
void advance(System& sys, Coupling& fluid, double duration, Effects&... effects) {
  const double t_end = sys.time() + duration;
  const double dt = sys.time_step() > 0.0 ? sys.time_step() : sys.auto_time_step();
  while (sys.time() < t_end - 0.5 * dt) sys.step(effects..., fluid);
}

}  // namespace sinkhole::coupling
