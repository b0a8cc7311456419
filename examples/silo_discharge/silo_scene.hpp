#pragma once
// The dry flat-bottom silo (DESIGN section 6, "dry silo, 2D slot" and "dry orifice, 3D";
// thesis Ch. 6, Table 6.1 and Eq. 5.8 = 2.17): a box of grains with a slot (2D) or a circular
// orifice (3D) of width D at the centre of its floor, discharged under gravity.
// The thesis gives no silo geometry; this one is a wide box (default 20 d across, 3D: 20 d x
// 20 d) filled 14 d high, with the opening's edge at least 5 d from the side walls.
//
//   SiloSetup s;  s.opening = 7.0;                     // D / d
//   auto bed = pack_silo<3>(s);                        // the floor still closed
//   SiloResult r = discharge_silo(bed, s);             // opens it; r.rate, r.clogged ...
//
// Physics (the choices are the docs' "soft contacts" argument, docs/silo.md):
//  - linear springs kn = ks = 2e3 N/m for 3 mm grains: kn / (m g / d) = 1.6e4, so static
//    overlaps under the 14 d fill stay near 1e-3 d and impact overlaps near 1e-2 d, while the
//    time step is sqrt(1e8 / 2e3) = 220 times that of Table 5.1's 1e8 N/m. Dry discharge
//    rates depend on geometry, friction and gravity, not on the stiffness, once overlaps are
//    small (the validation runs check this at 4x the stiffness);
//  - Coulomb friction mu = 0.5 for grains and walls (Table 5.1), a normal dashpot set by a
//    restitution of 0.5, no PFC local damping (it would take 10% off the free-fall gravity);
//  - grains 3 mm, diameters uniform in d (1 -/+ 0.1) (polydisperse, so disks do not crystallise),
//    2650 kg/m^3; 2D disks carry sphere masses (DESIGN section 3);
//  - packed layer by layer (dem/packing.hpp) to n = 0.4 (3D) or an areal 0.2 (2D), settled with
//    the floor closed; the opening is cut when the discharge starts (t = 0).
// A grain whose centre passes the floor plane through the opening is counted (erosion log) and
// removed. The steady rate is the least-squares slope of the discharged mass over a window that
// opens `window_start` after the start (the flow's start-up transient) and closes at the end or
// when half the grains have left. A run with no grain leaving for `clog_time` before half the
// grains have left is clogged (the opening jammed by an arch).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "sinkhole/dem.hpp"
#include "sinkhole/dem/packing.hpp"

namespace sinkhole::silo {

using namespace sinkhole::dem;

struct SiloSetup {
  double d = 3e-3;                 // mean grain diameter (m)
  double polydispersity = 0.1;     // diameters uniform in d (1 -/+ this)
  double density = 2650.0;         // grain density (kg/m^3)
  double opening = 6.0;            // D / d
  double width = 20.0;             // box width (3D: and depth) / d
  double height = 14.0;            // fill height / d
  double porosity = -1.0;          // packing target; < 0: 0.4 (3D) or an areal 0.2 (2D)
  double kn = 2e3;                 // normal = tangential stiffness (N/m)
  double mu = 0.5;                 // Coulomb friction, grains and walls (Table 5.1)
  double restitution = 0.5;        // sets the normal dashpot
  double duration = 0.4;           // s of discharge
  double sample_interval = 0.005;  // s between samples of the discharged mass
  double window_start = 0.1;       // s: the steady window opens here ...
  double window_fraction = 0.5;    // ... and closes when this fraction of the grains has left
  double clog_time = 0.15;         // s without a grain leaving: clogged
  std::uint64_t seed = 1;          // packing seed
  int threads = 1;
};

/// A packed silo with its floor still closed.
template <int Dim>
struct SiloBed {
  System<Dim> system;
  std::size_t floor_index = 0;
  double porosity = 0.0;           // achieved (3D; areal in 2D)
  double bulk_density = 0.0;       // rho_s (1 - n); 2D: sphere masses per slab volume (d thick)
};

struct SiloResult {
  std::vector<double> time, mass;  // discharged mass (kg) at each sample (s)
  double initial_mass = 0.0;       // kg
  std::size_t initial_grains = 0;
  std::size_t discharged_grains = 0;
  double rate = 0.0;               // steady mass rate (kg/s; 2D: the slab's sphere-mass disks)
  double rate_first_half = 0.0;    // the same over each half of the window (steadiness)
  double rate_second_half = 0.0;
  double window_lo = 0.0, window_hi = 0.0;  // s
  double bulk_density = 0.0;       // kg/m^3 (see SiloBed)
  double porosity = 0.0;
  bool clogged = false;
  bool steady = false;             // not clogged and the two half-window rates within 30%
  double last_exit = 0.0;          // s: the last grain leaving
  double end_time = 0.0;           // s: when the run stopped
};

/// Least-squares slope of y(t) over t in [a, b]; 0 with fewer than 3 points.
inline double slope(const std::vector<double>& t, const std::vector<double>& y, double a, double b) {
  double st = 0, sy = 0, stt = 0, sty = 0;
  double n = 0;
  for (std::size_t k = 0; k < t.size() && k < y.size(); ++k)
    if (t[k] >= a && t[k] <= b) {
      st += t[k];
      sy += y[k];
      stt += t[k] * t[k];
      sty += t[k] * y[k];
      n += 1.0;
    }
  if (n < 3) return 0.0;
  const double den = n * stt - st * st;
  return den > 0.0 ? (n * sty - st * sy) / den : 0.0;
}

template <int Dim>
LinearLaw<Dim> silo_law(const SiloSetup& s) {
  LinearLaw<Dim> law;
  law.normal.kn = s.kn;
  law.tangential.ks = s.kn;
  law.tangential.mu = s.mu;
  law.normal.damping = ViscousDamping::restitution(s.restitution);
  return law;
}

inline void check_setup(const SiloSetup& s) {
  require(std::isfinite(s.d) && s.d > 0.0, "silo: grain diameter must be positive");
  require(s.polydispersity >= 0.0 && s.polydispersity < 0.5, "silo: polydispersity must be in [0, 0.5)");
  require(std::isfinite(s.opening) && s.opening > 0.0, "silo: opening D/d must be positive");
  require(s.width >= s.opening + 2.0, "silo: the box (width " + std::to_string(s.width) +
                                          " d) must be at least 2 d wider than the opening (" +
                                          std::to_string(s.opening) + " d)");
  require(std::isfinite(s.height) && s.height >= 2.0, "silo: fill height must be at least 2 d");
  require(std::isfinite(s.kn) && s.kn > 0.0, "silo: stiffness must be positive");
  require(std::isfinite(s.duration) && s.duration > 0.0, "silo: duration must be positive");
  require(s.sample_interval > 0.0 && s.sample_interval < s.duration, "silo: sample interval must be in (0, duration)");
}

/// Packs the silo of `s` with the floor closed (the opening is ignored here).
template <int Dim>
SiloBed<Dim> pack_silo(const SiloSetup& s) {
  using VecD = Vec<Dim>;
  constexpr int v = vertical_axis<Dim>;
  check_setup(s);
  const double d = s.d;
  SystemSettings settings;
  settings.threads = s.threads;
  settings.local_damping = 0.0;
  settings.skin = 0.1 * d;
  const auto law = silo_law<Dim>(s);
  SiloBed<Dim> bed{System<Dim>(law, law, Domain<Dim>{}, settings), 0, 0.0, 0.0};
  System<Dim>& sys = bed.system;
  VecD lo = VecD::Zero(), hi = VecD::Constant(s.width * d);
  hi[v] = 3.0 * s.height * d;
  for (int k = 0; k < Dim - 1; ++k) {
    sys.add_wall(Wall<Dim>::plane(lo, VecD::Unit(k)));
    sys.add_wall(Wall<Dim>::plane(hi, -VecD::Unit(k)));
  }
  bed.floor_index = sys.add_wall(Wall<Dim>::plane(lo, VecD::Unit(v)));
  PackingSpec<Dim> spec;
  spec.lo = lo;
  spec.hi = hi;
  spec.hi[v] = s.height * d;
  spec.target_porosity = s.porosity > 0.0 ? s.porosity : (Dim == 3 ? 0.4 : 0.2);
  spec.seed = s.seed;
  spec.density = s.density;
  const auto gsd = GrainSizeDistribution::uniform((1.0 - s.polydispersity) * d, (1.0 + s.polydispersity) * d);
  const PackingReport rep = pack_layers(sys, spec, gsd);
  bed.porosity = rep.achieved_porosity;
  // bulk density from the grains' masses below the nominal top (2D: a slab d thick)
  double m = 0.0;
  for (std::size_t i = 0; i < sys.size(); ++i) m += sys.particles().mass[i];
  double volume = s.height * d;
  for (int k = 0; k < Dim - 1; ++k) volume *= s.width * d;
  if constexpr (Dim == 2) volume *= d;
  bed.bulk_density = m / volume;
  return bed;
}

/// Opens the floor of a copy of `bed` (a slot of width D in 2D, a circular orifice of
/// diameter D in 3D, D = s.opening d) and discharges it. `observe(system, discharged_mass)` is
/// called at every sample (for CSV rows and snapshots).
template <int Dim>
SiloResult discharge_silo(const SiloBed<Dim>& bed, const SiloSetup& s,
                          const std::type_identity_t<std::function<void(const System<Dim>&, double)>>& observe = {}) {
  using VecD = Vec<Dim>;
  constexpr int v = vertical_axis<Dim>;
  check_setup(s);
  System<Dim> sys = bed.system;
  SiloResult r;
  r.porosity = bed.porosity;
  r.bulk_density = bed.bulk_density;
  r.initial_grains = sys.size();
  for (std::size_t i = 0; i < sys.size(); ++i) r.initial_mass += sys.particles().mass[i];
  VecD centre = VecD::Constant(0.5 * s.width * s.d);
  centre[v] = 0.0;
  const Defect hole{Dim == 2 ? DefectShape::slot : DefectShape::circle, s.opening * s.d};
  sys.walls()[bed.floor_index] = Wall<Dim>::floor_with_orifice(0.0, centre, hole);
  sys.clear_erosion_log();
  sys.set_time(0.0);
  sys.set_time_step(sys.auto_time_step());
  Gravity<Dim> gravity;
  const auto per_sample =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(s.sample_interval / sys.time_step())));
  double m = 0.0;
  std::size_t seen = 0;
  r.time.push_back(0.0);
  r.mass.push_back(0.0);
  if (observe) observe(sys, 0.0);
  const double half = s.window_fraction * r.initial_mass;
  double t_half = s.duration;
  while (sys.time() < s.duration) {
    sys.run(per_sample, gravity);
    const auto& log = sys.erosion_log();
    for (; seen < log.size(); ++seen) {
      m += log[seen].mass;
      r.last_exit = log[seen].time;
    }
    r.time.push_back(sys.time());
    r.mass.push_back(m);
    if (observe) observe(sys, m);
    if (m >= half) {
      t_half = std::min(t_half, sys.time());
      if (sys.time() >= t_half + s.sample_interval * 3) break;  // a few samples past the window
    }
    if (m < half && sys.time() - r.last_exit > s.clog_time) {
      r.clogged = true;
      break;
    }
  }
  r.end_time = sys.time();
  r.discharged_grains = seen;
  r.window_lo = s.window_start;
  r.window_hi = std::min(t_half, r.end_time);
  if (!r.clogged && r.window_hi > r.window_lo) {
    const double mid = 0.5 * (r.window_lo + r.window_hi);
    r.rate = slope(r.time, r.mass, r.window_lo, r.window_hi);
    r.rate_first_half = slope(r.time, r.mass, r.window_lo, mid);
    r.rate_second_half = slope(r.time, r.mass, mid, r.window_hi);
    // an intermittent flow (arches forming and breaking) has no steady rate
    r.steady = r.rate > 0.0 && std::abs(r.rate_first_half - r.rate_second_half) < 0.3 * r.rate;
  }
  return r;
}

/// W = C' (D - k d)^beta fitted to measured rates (Eq. 2.17 with its exponent free).
struct BeverlooFit {
  double beta = 0.0;  // exponent
  double k = 0.0;     // D0 = D - k d
  double C = 0.0;     // prefactor C' of W = C' (D - k d)^beta
  double rms = 0.0;   // rms residual of log W
};

/// Fits log W = log C' + beta log(D - k d) with C', beta by least squares for each k on a fine
/// grid in [0, k_max) (k_max < min D / d), keeping the k of the smallest residual. With
/// `fixed_beta` > 0 the exponent is held there and C', k are fitted (Beverloo's C is defined
/// for beta = 2.5: with beta free, C' and k trade off against it).
inline BeverlooFit fit_beverloo(const std::vector<double>& D, const std::vector<double>& W, double d,
                                double k_max = 3.0, double fixed_beta = 0.0) {
  require(D.size() == W.size() && D.size() >= 3, "fit_beverloo: need at least three (opening, rate) pairs");
  for (std::size_t i = 0; i < D.size(); ++i)
    require(D[i] > 0.0 && W[i] > 0.0, "fit_beverloo: openings and rates must be positive");
  BeverlooFit best;
  best.rms = std::numeric_limits<double>::infinity();
  const double dmin = *std::min_element(D.begin(), D.end());
  for (int step = 0;; ++step) {
    const double k = 0.005 * step;
    if (k >= k_max || k * d >= dmin - 0.2 * d) break;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = static_cast<double>(D.size());
    std::vector<double> x(D.size()), y(D.size());
    for (std::size_t i = 0; i < D.size(); ++i) {
      x[i] = std::log(D[i] - k * d);
      y[i] = std::log(W[i]);
      sx += x[i]; sy += y[i]; sxx += x[i] * x[i]; sxy += x[i] * y[i];
    }
    const double beta = fixed_beta > 0.0 ? fixed_beta : (n * sxy - sx * sy) / (n * sxx - sx * sx);
    const double a = (sy - beta * sx) / n;
    double e = 0.0;
    for (std::size_t i = 0; i < D.size(); ++i) e += (y[i] - a - beta * x[i]) * (y[i] - a - beta * x[i]);
    e = std::sqrt(e / n);
    if (e < best.rms) best = {beta, k, std::exp(a), e};
  }
  return best;
}

}  // namespace sinkhole::silo
