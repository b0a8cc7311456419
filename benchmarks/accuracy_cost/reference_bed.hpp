#pragma once
// The reference case of the DEM and coupled rows of the accuracy-cost map (issue 7): a small 2D
// silo of sand disks over a floor slot, settled ONCE (deterministically, from a seed) and then
// copied for every sweep point, so that every knob value starts from the same grains.
//
// Geometry (Ch. 6 / Ch. 7 style 2D slot; the silo geometry is not in the thesis, DESIGN section 6):
//   box 30 mm wide (x in [0, W]), floor y = 0 with a centred slot of width 6 d_p (9 mm: 2D disks
//   jam below about 4 d_p), open top; disks of d in [1.35, 1.65] mm (1.5 mm +-10%, uniform by
//   number; Table 5.1's 1.5 mm grains) and 2650 kg/m^3 on a loose triangular lattice of 16 rows,
//   settled under gravity with the slot closed.
// Physics: Table 5.1 linear law (kn = ks, friction 0.5), PFC local damping 0.1. The bed settles for
//   0.12 s at kn = 1e5 N/m (overlaps below 1e-5 d_p even there) with local damping 0.3, to a
//   kinetic energy of about 1e-9 J (1e-5 J while the rows fall), and is then stiffened in stages to
//   1e8 N/m; every knob run sets its own stiffness, step, skin and damping 0.1 (a softer run sags
//   by its larger overlaps, below 1e-6 d_p at 1e6 N/m).
// Cost is measured as the CPU seconds of the single-threaded run (cpu_seconds()): on the shared
//   build machine the wall clock of a run varies several-fold with the other jobs.
// The window (common to every knob): the slot opens at t = 0 of the shared state and the run
//   lasts `window` s; the sand discharge rate (solid area per m of slot length per s: disk areas)
//   is the mean over [rate_from, window] of the band flux through the slot,
//     Q(t) = (1/h) sum_{grains centred over the slot, 0 < y < h} A_i (-v_y,i),  h = D/2,
//   sampled every `sample` s: a continuous function of the state (the count of discharged grains
//   is an integer that a short window resolves only to a grain). The discharged count is kept.
// Coupled variant: the same bed under water (water table 20 mm above the bed top, Darcy grid
//   Cartesian<2> from the floor to the bed top, defect = the slot faces of the floor at zero
//   pressure, DarcyConsistent drag + buoyancy), k0 = 0.025 m/s at n0 = 0.4 (Ch. 5 calibration).
#include <algorithm>
#include <time.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <sinkhole/coupling/darcy_coupling.hpp>
#include <sinkhole/darcy/flow.hpp>
#include <sinkhole/dem.hpp>

namespace sinkhole::accuracy_cost {

/// CPU seconds of the calling thread (the runs here are single-threaded).
inline double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// The knob values one run of the reference case uses (the presets of scene/accuracy.hpp map onto
/// these; the SI doubles of a benchmark, not the quantities of a scene file).
struct BedKnobs {
  double dt_safety = 0.2;          // dt = safety sqrt(m_min / k_max)
  double stiffness = 1.0e6;        // kn = ks (N/m)
  double skin = 0.15e-3;           // Verlet skin (m)
  // coupled runs only
  double coupling_interval = 1e-3;  // s
  coupling::PorosityMethod porosity = coupling::PorosityMethod::exact;
  double cell_size = 2.0;           // Darcy cell size in mean grain diameters
  double darcy_tolerance = 1e-8;    // relative residual of the steady solve
};

struct BedGeometry {
  double width = 0.030;            // m
  double d_mean = 1.5e-3;          // m
  double d_spread = 0.1;           // +- fraction of d_mean (uniform by number)
  double slot = 6.0;               // slot width in d_mean
  int rows = 16;
  double density = 2650.0;         // kg/m^3
  std::uint64_t seed = 20261215;
  double water_above_bed = 0.020;  // m (coupled)
  double k0 = 0.025;               // m/s at n0 (Ch. 5)
  double n0 = 0.4;
};

/// What one window produced.
struct WindowResult {
  double sand_rate = 0.0;        // m^2/s (solid area per m of slot; 2D), mean band flux over the rate window
  double water_rate = 0.0;       // m^2/s (per m), mean defect inflow over the rate window (coupled)
  double grains_out = 0.0;       // grains discharged in the whole window
  double wall_seconds = 0.0;     // CPU seconds of the run (cpu_seconds())
  double steps = 0.0;
  double rebuilds = 0.0;         // neighbour-list builds (dry)
  double exchanges = 0.0;        // coupled: Darcy exchanges
  std::vector<double> stress;    // vertical stress profile (N/m in 2D), see stress_profile
  std::vector<Vec<2>> final_state;       // positions at the end of the window (dry)
  std::vector<dem::GrainId> final_ids;   // their grain ids (storage order changes at rebuilds)
};

using Bed = dem::System<2>;

inline dem::LinearLaw<2> bed_law(double stiffness) {
  dem::LinearLaw<2> law = dem::table_5_1_law<2>();
  law.normal.kn = stiffness;
  law.tangential.ks = stiffness;
  return law;
}

/// The floor's wall index in the system below (a plane while settling, the slotted floor after).
inline constexpr std::size_t floor_wall = 0;

/// Builds and settles the bed (slot closed): same seed, same bed, bit for bit.
inline Bed settled_bed(const BedGeometry& g = {}, double settle_time = 0.12) {
  dem::SystemSettings s;
  s.local_damping = 0.3;
  s.threads = 1;
  const auto law = bed_law(1e5);
  Bed sys(law, law, dem::Domain<2>{}, s);
  sys.add_wall(dem::Wall<2>::plane(Vec<2>(0, 0), Vec<2>(0, 1)));        // floor (index 0)
  sys.add_wall(dem::Wall<2>::plane(Vec<2>(0, 0), Vec<2>(1, 0)));        // left
  sys.add_wall(dem::Wall<2>::plane(Vec<2>(g.width, 0), Vec<2>(-1, 0)));  // right
  const double dmax = g.d_mean * (1 + g.d_spread);
  const int cols = static_cast<int>(std::floor(g.width / (1.02 * dmax)));
  const double pitch = g.width / cols;
  const double row = 0.5 * std::sqrt(3.0) * pitch + 0.05 * dmax;
  std::mt19937_64 rng(g.seed);
  std::uniform_real_distribution<double> size(1 - g.d_spread, 1 + g.d_spread), jitter(-0.01, 0.01);
  for (int r = 0; r < g.rows; ++r) {
    const bool shifted = r % 2 == 1;
    for (int c = 0; c < (shifted ? cols - 1 : cols); ++c) {
      const double x = (c + (shifted ? 1.0 : 0.5) + jitter(rng)) * pitch;
      const double y = 0.5 * dmax + 0.01 * dmax + r * row;
      sys.add_grain(Vec<2>(x, y), 0.5 * g.d_mean * size(rng), g.density);
    }
  }
  sys.set_time_step(sys.auto_time_step());
  dem::Gravity<2> gravity;
  const auto steps = static_cast<std::size_t>(settle_time / sys.time_step());
  sys.run(steps, gravity);
  // Stiffen to the thesis's 1e8 N/m in three short stages (1e6: 5 ms, 1e7: 2 ms, 1e8: 1 ms), so
  // that the shared state carries the overlaps of Table 5.1's stiffness: a stiff run started
  // from softer overlaps would first push its grains apart.
  for (const auto& [k, t] : {std::pair{1e6, 5e-3}, std::pair{1e7, 2e-3}, std::pair{1e8, 1e-3}}) {
    sys.set_law(bed_law(k));
    sys.set_wall_law(bed_law(k));
    sys.set_time_step(sys.auto_time_step());
    sys.run(static_cast<std::size_t>(t / sys.time_step()), gravity);
  }
  for (auto& v : sys.particles().velocity) v.setZero();
  for (auto& w : sys.particles().spin) w = 0.0;
  sys.set_time(0.0);
  return sys;
}

/// Top of the bed: the highest grain top (m).
inline double bed_top(const Bed& b) {
  double top = 0.0;
  const auto& p = b.particles();
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.position[i].y() + p.radius[i]);
  return top;
}

/// Vertical stress profile sigma_yy in `slabs` horizontal slabs from the floor to the bed top,
/// by the Love–Weber sum over grain contacts with their contact point in the slab:
/// sigma_yy = (1/A) sum f_y l_y (l the branch vector, f the linear normal force kn * overlap).
inline std::vector<double> stress_profile(const Bed& b, int slabs = 6) {
  const auto& p = b.particles();
  const auto& nl = b.neighbor_list();
  const double kn = b.law().normal.kn;
  const double top = bed_top(b), h = top / slabs;
  double W = 0.0;
  for (const auto& w : b.walls())
    if (w.kind() == dem::Wall<2>::Kind::plane && std::abs(w.normal().x()) > 0.5) W = std::max(W, w.point().x());
  std::vector<double> s(static_cast<std::size_t>(slabs), 0.0);
  for (std::size_t i = 0; i + 1 < nl.offset.size() && i < p.size(); ++i)
    for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const std::uint32_t j = nl.neighbor[k];
      const Vec<2> d = p.position[i] - p.position[j];
      const double dist = d.norm(), rs = p.radius[i] + p.radius[j];
      if (dist >= rs || dist == 0.0) continue;
      const double fn = kn * (rs - dist);
      const double ny = d.y() / dist;
      const double yc = p.position[j].y() + (p.radius[j] - 0.5 * (rs - dist)) * ny;
      const int slab = std::clamp(static_cast<int>(yc / h), 0, slabs - 1);
      s[static_cast<std::size_t>(slab)] += fn * ny * ny * dist;
    }
  for (auto& v : s) v /= W * h;
  return s;
}

struct WindowSpec {
  double window = 0.05;           // s after the slot opens
  double rate_from = 0.015;       // s: the rate window is [rate_from, window]
  double sample = 2e-5;           // s between samples of the band flux
  bool open_slot = true;
  double gravity_scale = 1.0;     // the load-step window of the stress profile uses 2
};

namespace detail {
inline void prepare(Bed& b, const BedGeometry& g, const BedKnobs& k, const WindowSpec& w) {
  b.set_law(bed_law(k.stiffness));
  b.set_wall_law(bed_law(k.stiffness));
  dem::SystemSettings s = b.settings();
  s.local_damping = 0.1;
  s.skin = k.skin;
  s.safety = std::max(k.dt_safety, dem::default_time_step_safety);  // no warning above 0.2: a knob here
  b.set_settings(s);
  if (w.open_slot)
    b.walls()[floor_wall] =
        dem::Wall<2>::floor_with_orifice(0.0, Vec<2>(0.5 * g.width, 0.0), dem::Defect{dem::DefectShape::slot, g.slot * g.d_mean});
  b.set_time_step(k.dt_safety * b.stability_limit());
}

// The band flux Q(t) through the slot (see the top of this file), m^2/s.
inline double band_flux(const Bed& b, const BedGeometry& g) {
  const double half = 0.5 * g.slot * g.d_mean, xc = 0.5 * g.width, h = half;
  const auto& p = b.particles();
  double q = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<2>& x = p.position[i];
    if (x.y() > 0.0 && x.y() < h && std::abs(x.x() - xc) < half)
      q -= constants::pi * p.radius[i] * p.radius[i] * p.velocity[i].y();
  }
  return q / h;
}
}  // namespace detail

/// Dry window: the slot opens and the bed discharges (or, open_slot = false, a load step under
/// gravity_scale g settles); the shared state `start` is copied, never changed.
inline WindowResult run_dry(const Bed& start, const BedGeometry& g, const BedKnobs& k, const WindowSpec& w) {
  Bed b = start;
  detail::prepare(b, g, k, w);
  dem::Gravity<2> gravity(Vec<2>(0.0, -w.gravity_scale * constants::gravity));
  double q_sum = 0.0;
  std::size_t q_n = 0;
  const double t0 = cpu_seconds();
  const std::size_t builds0 = b.neighbor_list().build_count();
  const double dt = b.time_step();
  std::size_t steps = 0;
  double next = 0.0;
  while (b.time() < w.window - 0.5 * dt) {
    b.step(gravity);
    ++steps;
    if (b.time() >= next) {
      if (b.time() >= w.rate_from) {
        q_sum += detail::band_flux(b, g);
        ++q_n;
      }
      next += w.sample;
    }
  }
  WindowResult r;
  r.wall_seconds = cpu_seconds() - t0;
  r.steps = static_cast<double>(steps);
  r.rebuilds = static_cast<double>(b.neighbor_list().build_count() - builds0);
  r.sand_rate = q_n ? q_sum / static_cast<double>(q_n) : 0.0;
  r.grains_out = static_cast<double>(b.erosion_log().size());
  r.stress = stress_profile(b);
  r.final_state = b.particles().position;
  r.final_ids = b.particles().id;
  return r;
}

/// Coupled window: the same bed under water (see the top of this file).
template <class Closure = coupling::DarcyConsistent>
WindowResult run_wet(const Bed& start, const BedGeometry& g, const BedKnobs& k, const WindowSpec& w) {
  const double t0 = cpu_seconds();
  Bed b = start;
  detail::prepare(b, g, k, w);
  const double top = bed_top(b);
  const double h = k.cell_size * g.d_mean;
  const int nx = std::max(1, static_cast<int>(std::lround(g.width / h)));
  const int ny = std::max(1, static_cast<int>(std::lround(top / h)));
  darcy::Flow<Cartesian<2>> flow(darcy::Grid<Cartesian<2>>::uniform(Cartesian<2>{}, {0.0, 0.0}, {g.width, top}, {nx, ny}));
  const auto water = flow.boundary().add_head("water", darcy::Side{1, true}, top + g.water_above_bed);
  const double half = 0.5 * g.slot * g.d_mean, xc = 0.5 * g.width;
  // the slot's faces: those whose centre lies over the slot (at least one face)
  const double reach = std::max(half, 0.5 * g.width / nx);
  flow.boundary().add_defect("slot", darcy::Side{1, false}, [&](const auto& x) { return std::abs(x[0] - xc) < reach; }, 0.0);
  typename coupling::DarcyCoupling<Cartesian<2>, Closure>::Settings cs;
  cs.interval = k.coupling_interval;
  cs.law = {g.k0, g.n0};
  cs.porosity.method = k.porosity;
  cs.top_patch = water;
  cs.solver.tolerance = k.darcy_tolerance;
  cs.solver.throw_on_failure = false;
  cs.warn = [](const std::string&) {};
  coupling::DarcyCoupling<Cartesian<2>, Closure> fluid(flow, cs);
  dem::Gravity<2> gravity(Vec<2>(0.0, -w.gravity_scale * constants::gravity));
  double q_sum = 0.0, q_time = 0.0, s_sum = 0.0;
  std::size_t s_n = 0;
  const double dt = b.time_step();
  std::size_t steps = 0;
  double next = 0.0;
  while (b.time() < w.window - 0.5 * dt) {
    b.step(gravity, fluid);
    ++steps;
    if (b.time() >= w.rate_from) {
      q_sum += fluid.last_exchange().defect_flow * dt;
      q_time += dt;
    }
    if (b.time() >= next) {
      if (b.time() >= w.rate_from) {
        s_sum += detail::band_flux(b, g);
        ++s_n;
      }
      next += w.sample;
    }
  }
  WindowResult r;
  r.wall_seconds = cpu_seconds() - t0;
  r.steps = static_cast<double>(steps);
  r.exchanges = static_cast<double>(fluid.exchanges());
  r.sand_rate = s_n ? s_sum / static_cast<double>(s_n) : 0.0;
  r.water_rate = q_time > 0.0 ? q_sum / q_time : 0.0;
  r.grains_out = static_cast<double>(b.erosion_log().size());
  r.stress = stress_profile(b);
  return r;
}

/// A copy of the shared state with one grain moved by `dx` (m): the chaos floor. Granular flow
/// amplifies any difference (a round-off, a reordered sum) exponentially, so an error below
/// what this perturbation gives is invisible over the window.
inline Bed perturbed(const Bed& start, double dx = 1e-9) {
  Bed b = start;
  b.particles().position[b.size() / 2].x() += dx;
  b.structure_changed();
  return b;
}

}  // namespace sinkhole::accuracy_cost
