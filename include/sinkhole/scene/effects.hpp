#pragma once
// Effects of a Scene<Dim, Coord, Effects...> (scene.hpp), named at compile time:
//   Gravity                     g along -vertical (dem::Gravity)
//   Walls                       the container's walls (or a periodic floor) and the defect from
//                               [box] and [defect]; no per-step hook (walls are part of the System)
//   DarcyFlow<Solver, Closure>  the water: a darcy::Flow<Coord> on the bed and the
//                               coupling::DarcyCoupling<Coord, Closure> effect (drag; exchange
//                               every darcy.interval); Solver is a tag below, Closure one of
//                               coupling/closures.hpp
//   Buoyancy                    Eq. 5.2 below the free surface (through the coupling when DarcyFlow
//                               is listed, else a hydrostatic force of its own)
//   Supply                      dem::SupplyLayer: lost grains re-inserted on the surface (Fig. 5.2)
//   WaterLevel                  the reservoir level falls by the defect outflow (Eqs. 3.6/4.8);
//                               needs DarcyFlow
// Each tag E has a nested `State<Dim, Coord>` that the Scene holds by value; an effect that is not
// listed is not instantiated (no grid, no coupling, no field storage), and a State contributes
// only the DEM hooks it has (dem/effects.hpp detects them with requires clauses), so a dry scene
// steps exactly as the bare dem::System with dem::Gravity. Setup hooks, all optional:
//   setup_walls(ctx)  before packing (walls closed)     open(ctx)   after packing: open the defect
//   setup(ctx)        after packing or restore          save(w) / load(r)  extra checkpoint state
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>

#include "../core/coordinates.hpp"
#include "../coupling/buoyancy.hpp"
#include "../coupling/closures.hpp"
#include "../coupling/darcy_coupling.hpp"
#include "../coupling/voidage.hpp"
#include "../darcy/flow.hpp"
#include "../dem/effects.hpp"
#include "../dem/supply_layer.hpp"
#include "../dem/walls/wall.hpp"
#include "../io/checkpoint.hpp"
#include "config.hpp"
#include "geometry.hpp"

namespace sinkhole::scene {

/// What every setup hook sees.
template <int Dim, class System>
struct SetupContext {
  const Config& config;
  const SceneGeometry<Dim>& geometry;
  System& system;
  double surface = 0.0;        // sand surface (m): mean top of the packed bed
  bool buoyancy = false;       // Buoyancy listed
  bool water_level = false;    // WaterLevel listed
  bool darcy = false;          // DarcyFlow listed
};

// ---------------------------------------------------------------------------------------------
struct Gravity {
  template <int Dim, class Coord>
  struct State {
    dem::Gravity<Dim> gravity;
    void add_force(const dem::Particles<Dim>& p, std::size_t i, Vec<Dim>& f, dem::Spin<Dim>& t) const {
      gravity.add_force(p, i, f, t);
    }
  };
};

// ---------------------------------------------------------------------------------------------
struct Walls {
  template <int Dim, class Coord>
  struct State {
    std::size_t defect_wall = std::numeric_limits<std::size_t>::max();

    template <class Ctx>
    void setup_walls(Ctx& ctx) {
      const auto& g = ctx.geometry;
      constexpr int up = Dim - 1;
      auto& sys = ctx.system;
      if (g.periodic) {
        sys.add_wall(dem::Wall<Dim>::plane(g.lo, Vec<Dim>::Unit(up)));
        defect_wall = 0;
        return;
      }
      const std::size_t first = sys.walls().add_box(g.lo, g.hi, true);
      defect_wall = g.place == DefectPlace::side ? first : first + 2 * static_cast<std::size_t>(up);
    }
    template <class Ctx>
    void open(Ctx& ctx) {
      const auto& g = ctx.geometry;
      constexpr int up = Dim - 1;
      if (g.place == DefectPlace::floor)
        ctx.system.walls()[defect_wall] = dem::Wall<Dim>::floor_with_orifice(0.0, g.defect_centre, g.defect);
      else if (g.place == DefectPlace::side) {
        Vec<Dim> u = Vec<Dim>::Zero();
        if constexpr (Dim == 3) u = Vec<Dim>::UnitY();
        ctx.system.walls()[defect_wall] =
            dem::Wall<Dim>::plane_with_orifice(g.lo, Vec<Dim>::Unit(0), g.defect_centre, g.defect, u);
      }
      (void)up;
    }
  };
};

// ---------------------------------------------------------------------------------------------
/// Solver tags of DarcyFlow (darcy/linear_solve.hpp).
struct MultigridCG {
  static constexpr darcy::LinearSolver solver = darcy::LinearSolver::multigrid_cg;
};
struct JacobiCG {
  static constexpr darcy::LinearSolver solver = darcy::LinearSolver::cg_jacobi;
};

template <class Solver = MultigridCG, class Closure = coupling::DarcyConsistent>
struct DarcyFlow {
  template <int Dim, class Coord>
  class State {
    static_assert(Coord::space_dim == Dim, "DarcyFlow: the grid's coordinates are for another dimension");
    static_assert(std::is_same_v<Coord, Cartesian<Dim>>,
                  "DarcyFlow: scenes build Cartesian grids over the bed; for Polar or Axisymmetric grids build "
                  "the darcy::Flow and coupling::DarcyCoupling directly (coupling.hpp)");

  public:
    using Flow = darcy::Flow<Coord>;
    using Coupling = coupling::DarcyCoupling<Coord, Closure>;

    Flow& flow() { return *flow_; }
    const Flow& flow() const { return *flow_; }
    Coupling& coupling() { return *fluid_; }
    const Coupling& coupling() const { return *fluid_; }
    darcy::PatchId defect_patch() const { return defect_; }

    template <class Ctx>
    void setup(Ctx& ctx) {
      const auto& g = ctx.geometry;
      const auto& c = ctx.config;
      constexpr int up = Dim - 1;
      const double d = g.diameter;
      double h = c.si("darcy.cell_size");
      if (h <= 0.0) h = g.place == DefectPlace::none ? 2.0 * d : std::min(2.0 * d, g.defect.size / 3.0);
      typename darcy::Grid<Coord>::Point lo{}, hi{};
      typename darcy::Grid<Coord>::Index n{};
      for (int a = 0; a < Dim; ++a) {
        lo[a] = g.lo[a];
        hi[a] = a == up ? ctx.surface : g.hi[a];
        n[a] = std::max(1, static_cast<int>(std::lround((hi[a] - lo[a]) / h)));
      }
      flow_ = std::make_unique<Flow>(darcy::Grid<Coord>::uniform(Coord{}, lo, hi, n));
      const double level0 = ctx.surface + g.water_depth;  // free surface (datum: the floor)
      level_ = level0;
      top_ = flow_->boundary().add_head("water", darcy::Side{up, true}, level0);
      const double half = 0.5 * g.defect.size;
      auto inside = [&](const Vec<Dim>& x, int skip) {
        const bool circle = g.defect.shape == dem::DefectShape::circle;
        double r2 = 0.0;
        for (int a = 0; a < Dim; ++a) {
          if (a == skip) continue;
          const double u = x[a] - g.defect_centre[a];
          if (!circle && std::abs(u) > half) return false;
          r2 += u * u;
        }
        return !circle || r2 <= half * half;
      };
      if (g.place == DefectPlace::floor)
        defect_ = flow_->boundary().add_defect("defect", darcy::Side{up, false}, [&](const Vec<Dim>& x) { return inside(x, up); });
      else if (g.place == DefectPlace::side)
        defect_ = flow_->boundary().add_defect("defect", darcy::Side{0, false}, [&](const Vec<Dim>& x) { return inside(x, 0); });
      if (g.has_inlet()) {
        inlet_rate_ = g.inlet_rate;
        inlet_head_ = level0 + g.inlet_head;  // excess head over the free surface
        const double w = g.inlet_size > 0.0 ? 0.5 * g.inlet_size : std::numeric_limits<double>::infinity();
        inlet_ = flow_->boundary().add_head("inlet", darcy::Side{up, false}, inlet_head_, [&](const Vec<Dim>& x) {
          for (int a = 0; a < up; ++a)
            if (std::abs(x[a] - 0.5 * (g.lo[a] + g.hi[a])) > w) return false;
          return true;
        });
      }
      if (restored_head_.size() == flow_->size()) flow_->set_head(restored_head_);
      else flow_->set_head(level0);

      typename Coupling::Settings s;
      s.interval = c.si("darcy.interval");
      // k0 is given at the packed porosity; in 2D that is the 3D porosity of the areal voidage.
      const double n0 = Dim == 2 ? coupling::porosity_3d_from_2d(g.porosity) : g.porosity;
      s.law = darcy::PorosityLaw{c.si("water.conductivity"), n0};
      s.law.validate();
      for (int a = 0; a < up; ++a) s.porosity.periodic[a] = g.periodic;
      const std::string map = c.text("darcy.porosity_map");
      s.porosity.method = map == "subsampled" ? coupling::PorosityMethod::subsampled
                          : map == "measurement-sphere" ? coupling::PorosityMethod::measurement_sphere
                                                        : coupling::PorosityMethod::exact;
      s.buoyancy = ctx.buoyancy;
      s.solver.solver = Solver::solver;
      s.solver.tolerance = c.number("darcy.tolerance");
      s.top_patch = top_;
      s.reynolds_diameter = d;
      s.warn = [](const std::string& m) {  // the first few per process (the state is rebuilt at sync points)
        static int shown = 0;
        if (shown < 5) std::fprintf(stderr, "warning: %s\n", m.c_str());
        if (++shown == 5) std::fprintf(stderr, "warning: (further coupling warnings are not shown)\n");
      };
      if (ctx.water_level) {
        s.track_water_level = true;
        s.water.initial_level = restored_ ? restored_level_ : level0;
        s.water.sand_surface = ctx.surface;
        const double area = c.si("water.reservoir_area");
        s.water.area = area > 0.0 ? area : g.plan_area();
        s.water.sand_porosity = n0;
        s.water.drain_level = g.defect_elevation;
        s.water.datum = 0.0;
      }
      fluid_ = std::make_unique<Coupling>(*flow_, s);
      if (inlet_ >= 0) flow_->boundary().set_level(inlet_, inlet_head_ + inlet_rate_ * ctx.system.time());
      fluid_->exchange(ctx.system.particles(), ctx.system.time());
      time_ = ctx.system.time();
    }

    // ---- DEM hooks ----
    template <class S>
    void post_step(S& s) {
      time_ = s.time();
      if (inlet_ >= 0 && s.time() >= fluid_->next_exchange_time() - 0.5 * s.time_step())
        flow_->boundary().set_level(inlet_, inlet_head_ + inlet_rate_ * s.time());
      fluid_->post_step(s);
    }
    void add_force(const dem::Particles<Dim>& p, std::size_t i, Vec<Dim>& f, dem::Spin<Dim>& t) const {
      fluid_->add_force(p, i, f, t);
    }

    // ---- checkpoint ----
    void save(io::ArchiveWriter& w) const {
      w.section("darcy");
      w.write(flow_->head());
      // the level at the save time: the last exchange's outflow over the time since (Eq. 3.6)
      double level = fluid_->water_level();
      if (fluid_->settings().track_water_level) {
        coupling::WaterLevel wl = fluid_->water();
        const auto& r = fluid_->last_exchange();
        wl.advance(r.defect_flow, time_ - r.time, time_);
        level = wl.level();
      }
      w.write(level);
    }
    void load(io::ArchiveReader& r) {
      r.section("darcy");
      r.read(restored_head_, "the head field");
      r.read(restored_level_, "the water level");
      restored_ = true;
    }

  private:
    std::unique_ptr<Flow> flow_;
    std::unique_ptr<Coupling> fluid_;
    darcy::PatchId top_ = -1, defect_ = -1, inlet_ = -1;
    double inlet_head_ = 0.0, inlet_rate_ = 0.0, level_ = 0.0, time_ = 0.0;
    std::vector<double> restored_head_;
    double restored_level_ = 0.0;
    bool restored_ = false;
  };
};

// ---------------------------------------------------------------------------------------------
struct Buoyancy {
  template <int Dim, class Coord>
  struct State {
    bool own = false;  // no DarcyFlow: hydrostatic buoyancy below a fixed free surface
    double level = 0.0;
    template <class Ctx>
    void setup(Ctx& ctx) {
      own = !ctx.darcy;
      level = ctx.surface + ctx.geometry.water_depth;
    }
    void add_force(const dem::Particles<Dim>& p, std::size_t i, Vec<Dim>& f, dem::Spin<Dim>&) const {
      if (own && p.inv_mass[i] > 0.0 && p.position[i][Dim - 1] <= level)
        f += coupling::buoyancy_force<Dim>(dem::sphere_volume(p.radius[i]));  // Eq. 5.2
    }
  };
};

// ---------------------------------------------------------------------------------------------
struct Supply {
  template <int Dim, class Coord>
  struct State {
    std::optional<dem::SupplyLayer<Dim>> layer;
    template <class Ctx>
    void setup(Ctx& ctx) {
      const auto& g = ctx.geometry;
      double t = ctx.config.si("supply.thickness");
      if (t <= 0.0) t = 4.0 * g.diameter * (1.0 + g.spread);
      Vec<Dim> lo = g.lo, hi = g.hi;
      lo[Dim - 1] = ctx.surface;
      hi[Dim - 1] = std::min(g.hi[Dim - 1], ctx.surface + t);
      layer.emplace(lo, hi);
      layer->start(ctx.system);
    }
    template <class S>
    void post_step(S& s) {
      layer->post_step(s);
    }
  };
};

// ---------------------------------------------------------------------------------------------
struct WaterLevel {
  template <int Dim, class Coord>
  struct State {};
};

// ---- traits ----
template <class E>
struct is_darcy_flow : std::false_type {};
template <class S, class C>
struct is_darcy_flow<DarcyFlow<S, C>> : std::true_type {};

}  // namespace sinkhole::scene
