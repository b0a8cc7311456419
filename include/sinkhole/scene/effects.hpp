#pragma once
// Effects of a Scene<Dim, Coord, Effects...> (scene.hpp), named at compile time:
//   Gravity                     g along -vertical (dem::Gravity)
//   Walls                       the container's walls (or a periodic floor), the pipe and the
//                               defect from [box], [pipe] and [defect]; no per-step hook (walls
//                               are part of the System)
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
#include <cstdint>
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
      if (g.wedge) {  // the floor and the two outer walls; x = 0 and y = 0 are the periodic sides
        defect_wall = sys.add_wall(dem::Wall<Dim>::plane(g.lo, Vec<Dim>::Unit(up)));
        for (int a = 0; a < up; ++a) sys.add_wall(dem::Wall<Dim>::plane(g.hi, -Vec<Dim>::Unit(a)));
        return;
      }
      std::size_t first = 0;
      if (g.periodic_y) {  // walls at x = 0 and box.width and the floor; y is periodic
        first = sys.add_wall(dem::Wall<Dim>::plane(g.lo, Vec<Dim>::Unit(0)));
        sys.add_wall(dem::Wall<Dim>::plane(g.hi, -Vec<Dim>::Unit(0)));
        const std::size_t floor = sys.add_wall(dem::Wall<Dim>::plane(g.lo, Vec<Dim>::Unit(up)));
        defect_wall = g.place == DefectPlace::side ? first : floor;
      } else {
        first = sys.walls().add_box(g.lo, g.hi, true);
        defect_wall = g.place == DefectPlace::side ? first : first + 2 * static_cast<std::size_t>(up);
      }
      if (g.has_pipe()) {  // closed while packing (the packing fills only the space outside it)
        defect_wall = sys.add_wall(dem::Wall<Dim>::pipe(g.pipe_centre, g.pipe_radius));
      }
    }
    template <class Ctx>
    void open(Ctx& ctx) {
      const auto& g = ctx.geometry;
      constexpr int up = Dim - 1;
      if (g.place == DefectPlace::floor)
        ctx.system.walls()[defect_wall] = dem::Wall<Dim>::floor_with_orifice(0.0, g.defect_centre, g.defect);
      else if (g.place == DefectPlace::pipe)
        ctx.system.walls()[defect_wall] = dem::Wall<Dim>::pipe(g.pipe_centre, g.pipe_radius, g.defect, g.defect_angle);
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
    static constexpr bool polar = std::is_same_v<Coord, Polar>;
    static constexpr bool axisymmetric = std::is_same_v<Coord, Axisymmetric>;
    static_assert(std::is_same_v<Coord, Cartesian<Dim>> || polar || axisymmetric, "DarcyFlow: an unknown grid");
    static constexpr const char* grid_key = polar ? "polar" : axisymmetric ? "axisymmetric" : "cartesian";

  public:
    using Flow = darcy::Flow<Coord>;
    using Coupling = coupling::DarcyCoupling<Coord, Closure>;

    Flow& flow() { return *flow_; }
    const Flow& flow() const { return *flow_; }
    Coupling& coupling() { return *fluid_; }
    const Coupling& coupling() const { return *fluid_; }
    darcy::PatchId defect_patch() const { return defect_; }
    // 3D pipe on a Cartesian grid (drain_pipe): per cell 1 = sealed / open pipe cell, 1 = held at
    // n0, the volume fraction inside the pipe; the open faces' total area (m^2) and count
    const std::vector<std::uint8_t>& sealed_cells() const { return sealed_; }
    const std::vector<std::uint8_t>& open_cells() const { return open_; }
    const std::vector<std::uint8_t>& far_field_cells() const { return far_field_; }
    const std::vector<double>& excluded_fraction() const { return excluded_; }
    double orifice_area() const { return orifice_area_; }
    std::size_t orifice_faces() const { return orifice_faces_; }

    template <class Ctx>
    void setup(Ctx& ctx) {
      const auto& g = ctx.geometry;
      const auto& c = ctx.config;
      const double d = g.diameter;
      require(c.text("darcy.grid") == grid_key, c.where("darcy.grid") + ": this scene type builds a " + grid_key + " grid");
      require(c.text("darcy.closure") == Closure::name(), c.where("darcy.closure") + ": this scene type drags the grains with the " + Closure::name() + " closure");
      if (c.flag("darcy.relative_flux")) {
        require(Closure::darcy_consistent, c.where("darcy.relative_flux") + ": only with darcy.closure = \"darcy-consistent\" (" +
                                               Closure::name() + " already acts on the relative velocity)");
        require(c.text("darcy.flow_law") == "darcy", c.where("darcy.relative_flux") + ": only with Darcy's law (darcy.flow_law = \"darcy\")");
      }
      require(axisymmetric || !g.wedge, c.where("box.wedge") + ": a wedge scene's water is on the axisymmetric grid "
                                                              "(darcy.grid = \"axisymmetric\")");
      // k0 is given at the packed porosity; in 2D that is the 3D porosity of the areal voidage.
      const double n0 = Dim == 2 ? coupling::porosity_3d_from_2d(g.porosity) : g.porosity;
      require(c.number("darcy.max_porosity") > n0, c.where("darcy.max_porosity") + ": must exceed the packed porosity " +
                                                       std::to_string(n0) + " (the porosity law's upper clamp)");
      double h = c.si("darcy.cell_size");
      if (h <= 0.0) h = g.place == DefectPlace::none ? 2.0 * d : std::min(2.0 * d, g.defect.size / 3.0);
      double surface = ctx.surface;  // the fluid domain's sand surface (datum: the floor)
      if constexpr (polar) surface = build_polar(ctx, h);
      else if constexpr (axisymmetric) build_axisymmetric(ctx, h);
      else build_cartesian(ctx, h);
      const double level0 = surface + g.water_depth;  // free surface
      level_ = level0;
      flow_->boundary().set_level(top_, level0);
      if (restored_head_.size() == flow_->size()) flow_->set_head(restored_head_);
      else flow_->set_head(level0);

      typename Coupling::Settings s;
      s.interval = c.si("darcy.interval");
      s.law = darcy::PorosityLaw{c.si("water.conductivity"), n0};
      s.law.n_max = c.number("darcy.max_porosity");
      s.law.validate();
      if constexpr (axisymmetric) {
        s.porosity.wedge_angle = g.wedge ? 0.5 * constants::pi : 2.0 * constants::pi;
        s.porosity.wedge_mid_azimuth = g.wedge ? 0.25 * constants::pi : 0.0;
      } else if constexpr (!polar) {
        for (int a = 0; a < Dim - 1; ++a) s.porosity.periodic[a] = g.periodic_along(a);
      }
      s.far_field = far_field_;
      s.sealed = sealed_;
      s.open = open_;
      s.excluded = excluded_;
      const std::string map = c.text("darcy.porosity_map");
      s.porosity.method = map == "subsampled" ? coupling::PorosityMethod::subsampled
                          : map == "measurement-sphere" ? coupling::PorosityMethod::measurement_sphere
                                                        : coupling::PorosityMethod::exact;
      s.porosity.measurement_radius = c.si("darcy.measurement_radius");
      require(s.porosity.measurement_radius == 0.0 || s.porosity.method == coupling::PorosityMethod::measurement_sphere,
              c.where("darcy.measurement_radius") + ": only with darcy.porosity_map = \"measurement-sphere\"");
      s.porosity.threads = static_cast<int>(c.integer("run.threads"));
      s.buoyancy = ctx.buoyancy;
      s.solver.solver = Solver::solver;
      s.solver.tolerance = c.number("darcy.tolerance");
      s.top_patch = top_;
      s.reynolds_diameter = d;
      if (c.text("darcy.flow_law") == "forchheimer") s.forchheimer = c.number("darcy.forchheimer_constant");
      s.relative_flux = c.flag("darcy.relative_flux");
      s.warn = [](const std::string& m) {  // the first few per process (the state is rebuilt at sync points)
        static int shown = 0;
        if (shown < 5) std::fprintf(stderr, "warning: %s\n", m.c_str());
        if (++shown == 5) std::fprintf(stderr, "warning: (further coupling warnings are not shown)\n");
      };
      if (ctx.water_level) {
        s.track_water_level = true;
        s.water.initial_level = restored_ ? restored_level_ : level0;
        s.water.sand_surface = surface;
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

    // Cartesian cells of size h over the bed (box x floor..surface); head on top, the defect on
    // the floor or the side wall, the optional floor inlet; pipe scenes drain into the pipe's
    // cells (drain_pipe).
    template <class Ctx>
    void build_cartesian(Ctx& ctx, double h) {
      const auto& g = ctx.geometry;
      const auto& c = ctx.config;
      constexpr int up = Dim - 1;
      typename darcy::Grid<Coord>::Point lo{}, hi{};
      typename darcy::Grid<Coord>::Index n{};
      for (int a = 0; a < Dim; ++a) {
        lo[a] = g.lo[a];
        hi[a] = a == up ? ctx.surface : g.hi[a];
        n[a] = std::max(1, static_cast<int>(std::lround((hi[a] - lo[a]) / h)));
      }
      if (g.has_pipe()) {
        require(g.place == DefectPlace::pipe, c.where("defect.kind") + ": a pipe scene with water drains "
                                              "through the pipe's defect (defect.kind = \"pipe\")");
        require(!g.has_inlet(), c.where("water.inlet_head") + ": a pipe scene has no floor inlet");
        // across (x) and along (y) the pipe: cells of D / ceil(D / h) with edges on the defect's
        // rim (its footprint is then whole faces: D x D open at the crown), the same width out
        // to the walls (the last cell on each side 0.5 to 1.5 of it); a slot (a slit along the
        // whole pipe) and the vertical are uniform
        const bool slit = g.defect.shape == dem::DefectShape::slot;
        std::array<std::vector<double>, Dim> e;
        for (int a = 0; a < Dim; ++a)
          e[a] = a == up || (slit && a == 1) ? darcy::uniform_edges(lo[a], hi[a], n[a])
                                              : darcy::refined_edges(lo[a], hi[a], g.defect_centre[a] - 0.5 * g.defect.size,
                                                                     g.defect_centre[a] + 0.5 * g.defect.size, h, 1.0);
        flow_ = std::make_unique<Flow>(darcy::Grid<Coord>(Coord{}, std::move(e)));
      } else {
        flow_ = std::make_unique<Flow>(darcy::Grid<Coord>::uniform(Coord{}, lo, hi, n));
      }
      top_ = flow_->boundary().add_head("water", darcy::Side{up, true}, 0.0);
      if (g.has_pipe()) {
        drain_pipe(ctx);
        return;
      }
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
        inlet_head_ = ctx.surface + g.water_depth + g.inlet_head;  // excess head over the free surface
        const double w = g.inlet_size > 0.0 ? 0.5 * g.inlet_size : std::numeric_limits<double>::infinity();
        inlet_ = flow_->boundary().add_head("inlet", darcy::Side{up, false}, inlet_head_, [&](const Vec<Dim>& x) {
          for (int a = 0; a < up; ++a)
            if (std::abs(x[a] - 0.5 * (g.lo[a] + g.hi[a])) > w) return false;
          return true;
        });
      }
    }

    // 3D pipe on the Cartesian grid (Sec. 7.3.2's drained pipe, Fig. 4.14's crown orifice): every
    // cell whose centre lies inside the pipe (distance from the axis < R) is a fixed cell at the
    // head of its centre's elevation (zero pressure: a free-draining pipe; phi's datum is the
    // floor, as the top patch's). A pipe cell is open (water without sand) when it shares a face
    // with a sand cell whose face centre lies in the defect's footprint, else sealed (the pipe
    // wall). The footprint is measured as the DEM wall measures its hole (dem/walls/wall.hpp), in
    // the pipe's frame at the defect centre: u along the tangent (-sin a, cos a) of the cross
    // section, w along the axis (3D: y), on the defect's side of the axis (radial component > 0):
    // |u| < D/2 (a slot: 2D, or a slit along the whole 3D pipe), |u|, |w| < D/2 (square) or
    // u^2 + w^2 < (D/2)^2 (circle), at the face centre. Any defect
    // angle alpha works (read_geometry keeps the defect above the floor; away from the crown the
    // footprint is a staircase of whole faces). Sand cells cut by the pipe's surface
    // measure their porosity over the part outside the pipe (the excluded fraction, from 8 x 8
    // sub-samples of the cross section).
    template <class Ctx>
    void drain_pipe(Ctx& ctx) {
      const auto& g = ctx.geometry;
      const auto& c = ctx.config;
      constexpr int up = Dim - 1;
      const auto& gr = flow_->grid();
      const double R = g.pipe_radius;
      auto radius = [&](const Vec<Dim>& x) { return std::hypot(x[0] - g.pipe_centre[0], x[up] - g.pipe_centre[up]); };
      const std::size_t N = gr.size();
      std::vector<std::uint8_t> pipe(N, 0);
      for (std::size_t k = 0; k < N; ++k) pipe[k] = radius(gr.cell_centre_cartesian(k)) < R;
      const double ca = std::cos(g.defect_angle), sa = std::sin(g.defect_angle), half = 0.5 * g.defect.size;
      const double rim = half * (1.0 - 1e-9);  // a face centred on the rim is the footprint's side: closed
      auto in_footprint = [&](const Vec<Dim>& x) {
        const double a = x[0] - g.pipe_centre[0], b = x[up] - g.pipe_centre[up];
        if (a * ca + b * sa <= 0.0) return false;  // the far side of the pipe
        const double u = -a * sa + b * ca, w = Dim == 3 ? x[1] - g.defect_centre[1] : 0.0;
        if (g.defect.shape == dem::DefectShape::slot) return std::abs(u) < rim;
        if (g.defect.shape == dem::DefectShape::circle) return u * u + w * w < rim * rim;
        return std::abs(u) < rim && std::abs(w) < rim;
      };
      open_.assign(N, 0);
      sealed_.assign(N, 0);
      far_field_.assign(N, 0);
      excluded_.assign(N, 0.0);
      orifice_area_ = 0.0;
      orifice_faces_ = 0;
      for (std::size_t k = 0; k < N; ++k) {
        if (!pipe[k]) continue;
        const auto xc = gr.cell_centre_cartesian(k);
        for (int a = 0; a < Dim; ++a)
          for (int hi_side = 0; hi_side < 2; ++hi_side) {
            const int i = gr.index_along(k, a);
            if (hi_side ? i + 1 >= gr.cells(a) : i == 0) continue;
            const std::size_t nb = hi_side ? k + gr.stride(a) : k - gr.stride(a);
            if (pipe[nb]) continue;
            const darcy::Side side{a, hi_side == 1};
            if (!in_footprint(gr.coord().to_cartesian(gr.face_centre(k, side)))) continue;
            open_[k] = 1;
            orifice_area_ += gr.face_area(k, side);
            ++orifice_faces_;
          }
        flow_->boundary().fix_cell(k, xc[up]);
        sealed_[k] = !open_[k];
        far_field_[k] = 1;  // no sand inside: hold n0 (its k is overridden) rather than clamp an empty cell
      }
      require(orifice_faces_ > 0, c.where("darcy.cell_size") + ": the Cartesian grid is too coarse to open any cell "
                                  "face in the pipe's defect (no cell centre lies inside the pipe under it); use "
                                  "cells smaller than the pipe's radius and the defect");
      // the volume fraction of each cell inside the pipe (cells near the surface only)
      const int m = 8;
      for (std::size_t k = 0; k < N; ++k) {
        if (pipe[k]) continue;
        const auto xc = gr.cell_centre_cartesian(k);
        double hmax = 0.0;
        std::array<double, Dim> w{};
        const auto idx = gr.unravel(k);
        for (int a = 0; a < Dim; ++a) {
          const auto& e = gr.edges(a);
          w[a] = e[static_cast<std::size_t>(idx[a]) + 1] - e[static_cast<std::size_t>(idx[a])];
          hmax = std::max(hmax, w[a]);
        }
        if (radius(xc) > R + hmax) continue;
        int inside = 0;
        for (int i = 0; i < m; ++i)
          for (int j = 0; j < m; ++j) {  // the pipe is a cylinder along y: sample x and the vertical
            Vec<Dim> x = xc;
            x[0] += ((i + 0.5) / m - 0.5) * w[0];
            x[up] += ((j + 0.5) / m - 0.5) * w[up];
            inside += radius(x) < R;
          }
        excluded_[k] = static_cast<double>(inside) / (m * m);
      }
    }

    // The Polar grid of Eq. 7.14 around a semicircular pipe on the floor (Sec. 7.3.2, Fig. 7.3a):
    // r from the pipe surface R to darcy.outer_radius, theta from 0 to pi (the floor on either
    // side of the pipe is impermeable). Radial cells start at h on the pipe and grow by 6% per
    // cell; in theta the defect's arc holds cells of h / R and the rest grows from it by 6%. The
    // outer arc carries the head of the sand surface (its top is the surface above the pipe's
    // crown), the slot's faces on the pipe the elevation head (zero pressure in the pipe). Cells
    // whose centre lies outside the DEM bed (beyond the side walls or above the bed surface) hold
    // the packed porosity: the sand there is not simulated. Returns the fluid's sand surface.
    template <class Ctx>
    double build_polar(Ctx& ctx, double h) {
      const auto& g = ctx.geometry;
      const auto& c = ctx.config;
      if constexpr (Dim == 2) {
        require(g.place == DefectPlace::pipe && g.pipe_centre[1] == 0.0,
                c.where("darcy.grid") + ": the Polar grid needs a pipe on the floor (pipe.centre_height = 0) "
                                        "with its defect (defect.kind = \"pipe\")");
        require(!g.has_inlet(), c.where("water.inlet_head") + ": a Polar scene has no floor inlet");
        const double R = g.pipe_radius;
        double r_out = c.si("darcy.outer_radius");
        if (r_out <= 0.0) r_out = ctx.surface;
        require(r_out >= R + 4.0 * h, c.where("darcy.outer_radius") + ": the fluid domain must reach at least four "
                                                                     "cells beyond the pipe's surface");
        const double ratio = 1.06;
        const int nr = std::max(4, static_cast<int>(std::ceil(std::log1p((r_out - R) * (ratio - 1.0) / h) / std::log(ratio))));
        const double half = std::asin(0.5 * g.defect.size / R);  // the slot's half-angle (a chord D)
        const double a0 = g.defect_angle;
        darcy::Grid<Coord> grid(Polar(g.pipe_centre), {darcy::graded_edges(R, r_out, nr, ratio),
                                                       darcy::refined_edges(0.0, constants::pi, a0 - half, a0 + half, h / R, ratio)});
        flow_ = std::make_unique<Flow>(std::move(grid));
        top_ = flow_->boundary().add_head("water", darcy::Side{0, true}, 0.0);
        defect_ = flow_->boundary().add_defect("defect", darcy::Side{0, false}, [&](const Vec<Dim>& x) {
          const Vec<Dim> u = x - g.pipe_centre;
          return std::abs(std::atan2(u[1], u[0]) - a0) < half;
        });
        const auto& gr = flow_->grid();
        far_field_.assign(gr.size(), 0);
        for (std::size_t k = 0; k < gr.size(); ++k) {
          const Vec<Dim> x = gr.cell_centre_cartesian(k);
          far_field_[k] = x[0] < g.lo[0] || x[0] > g.hi[0] || x[1] > ctx.surface;
        }
        return std::max(r_out, ctx.surface);
      } else {
        (void)ctx;
        (void)h;
        return 0.0;
      }
    }

    // The axisymmetric (r, z) grid of Sec. 4.3.5 about the vertical axis through a circular floor
    // orifice: r from the axis to box.width in a wedge scene (the quarter box's inscribed
    // quadrant; its corners beyond lie outside the fluid domain and feel buoyancy only), else to
    // the nearest side wall; z from the floor to the sand surface. In r, uniform cells of about h
    // over the orifice (an edge exactly at its rim) growing by 6% per cell outwards. Head on top,
    // the orifice's faces at the elevation head, the outer cylinder and the rest of the floor
    // impermeable.
    template <class Ctx>
    void build_axisymmetric(Ctx& ctx, double h) {
      const auto& g = ctx.geometry;
      const auto& c = ctx.config;
      if constexpr (Dim == 3) {
        require(g.place == DefectPlace::floor && g.defect.shape == dem::DefectShape::circle,
                c.where("darcy.grid") + ": the axisymmetric grid needs a circular floor orifice (defect.kind = \"floor\", "
                                        "defect.shape = \"circle\")");
        require(!g.has_inlet(), c.where("water.inlet_head") + ": an axisymmetric scene has no floor inlet");
        const double a = 0.5 * g.defect.size;
        double r_out = std::min(g.hi[0] - g.defect_centre[0], g.hi[1] - g.defect_centre[1]);
        if (!g.wedge) r_out = std::min({r_out, g.defect_centre[0] - g.lo[0], g.defect_centre[1] - g.lo[1]});
        require(r_out > a + h, c.where("darcy.cell_size") + ": the grid needs at least one cell between the orifice's rim "
                                                          "and the outer wall");
        const int nz = std::max(2, static_cast<int>(std::lround(ctx.surface / h)));
        darcy::Grid<Coord> grid(Axisymmetric(Vec<2>(g.defect_centre[0], g.defect_centre[1])),
                                {darcy::refined_edges(0.0, r_out, 0.0, a, h, 1.06), darcy::uniform_edges(0.0, ctx.surface, nz)});
        flow_ = std::make_unique<Flow>(std::move(grid));
        top_ = flow_->boundary().add_head("water", darcy::Side{1, true}, 0.0);
        defect_ = flow_->boundary().add_defect("defect", darcy::Side{1, false}, [&](const Vec<Dim>& x) {
          return std::hypot(x[0] - g.defect_centre[0], x[1] - g.defect_centre[1]) < a;
        });
      } else {
        (void)ctx;
        (void)h;
      }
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
    std::vector<std::uint8_t> far_field_, sealed_, open_;
    std::vector<double> excluded_;
    double orifice_area_ = 0.0;
    std::size_t orifice_faces_ = 0;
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
      dem::SupplySettings<Dim> set;
      set.lo = lo;
      set.hi = hi;
      set.interval = ctx.config.si("supply.interval");
      layer.emplace(set);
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
