#pragma once
// Shared scenes and measurements of the DEM validation runs (validation_*.cpp, label
// validation) and their short variants in the default suite (test_silo.cpp, test_jamming.cpp,
// test_repose.cpp, test_column.cpp):
//  - the flat-bottom silo (examples/silo_discharge/silo_scene.hpp: one scene for the example,
//    the tests and the validation runs) and jamming statistics over seeds;
//  - the Beverloo fit W = C' (D - k d)^beta with C', k and beta free;
//  - the vertical stress of a bed in horizontal slices from its contact forces (Love's formula);
//  - a poured heap on a rough base and the slope of its flanks.
// Soft contacts throughout (docs/silo.md): the rates, stresses and angles measured here are
// set by geometry, friction and gravity once overlaps are small (<= 1e-2 d).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "../../examples/silo_discharge/silo_scene.hpp"
#include "sinkhole/dem.hpp"
#include "sinkhole/dem/packing.hpp"

namespace sinkhole::validation {

using namespace sinkhole::dem;
using namespace sinkhole::silo;

// ------------------------------------------------------------- jamming ----

struct JamStatistics {
  std::vector<bool> sustained;         // per seed: no clog during the run and grains flowing
  std::vector<std::size_t> discharged; // grains out, per seed
  std::size_t sustained_count() const {
    return static_cast<std::size_t>(std::count(sustained.begin(), sustained.end(), true));
  }
  /// The median run (over seeds) is sustained: more than half the seeds.
  bool median_sustained() const { return 2 * sustained_count() > sustained.size(); }
};

/// Discharges `beds` (one packing per seed) through an opening of D/d = `opening`. A run is
/// sustained when it does not clog (no clog_time pause) before its end and at least
/// `min_grains` grains left.
template <int Dim>
JamStatistics jam_statistics(const std::vector<SiloBed<Dim>>& beds, SiloSetup s, double opening,
                             std::size_t min_grains = 50) {
  JamStatistics j;
  s.opening = opening;
  for (const auto& bed : beds) {
    const SiloResult r = discharge_silo(bed, s);
    j.sustained.push_back(!r.clogged && r.discharged_grains >= min_grains);
    j.discharged.push_back(r.discharged_grains);
  }
  return j;
}

// --------------------------------------------------------------- stress ----

/// Vertical stress sigma_zz (Pa, compression positive) averaged over horizontal slices
/// [z_k, z_k+1) from the contact forces (grain pairs and walls): Love's formula
/// sigma_zz = (1/V) sum_c f_z l_z with each branch vector l (centre to centre, or wall contact
/// point to centre) split between the slices it crosses, i.e. the slice average of the force
/// carried across horizontal planes. `area` is the slices' horizontal area (m^2).
template <int Dim, class Law>
std::vector<double> vertical_stress(const System<Dim, Law>& sys, const std::vector<double>& z, double area) {
  constexpr int v = Dim - 1;
  const auto& p = sys.particles();
  const auto& nl = sys.neighbor_list();
  const Law& law = sys.law();
  std::vector<double> s(z.size() - 1, 0.0);
  // f_z sign(l_z) times the length of the branch's vertical extent [za, zb] in each slice
  auto add = [&](double za, double zb, double fz_sign) {
    if (za > zb) std::swap(za, zb);
    for (std::size_t k = 0; k < s.size(); ++k) {
      const double len = std::min(zb, z[k + 1]) - std::max(za, z[k]);
      if (len > 0.0) s[k] += fz_sign * len;
    }
  };
  EnergyTally tally;
  ContactKinematics<Dim> k{};
  for (std::size_t i = 0; i + 1 < nl.offset.size() && i < p.size(); ++i) {
    for (std::uint32_t q = nl.offset[i]; q < nl.offset[i + 1]; ++q) {
      const std::uint32_t j = nl.neighbor[q];
      const Vec<Dim> dvec = nl.separation(p.position[i], p.position[j]);
      const double rs = p.radius[i] + p.radius[j];
      const double dist = dvec.norm();
      if (dist >= rs || dist == 0.0) continue;
      k.n = dvec / dist;
      k.overlap = rs - dist;
      k.r_eff = p.radius[i] * p.radius[j] / rs;
      k.m_eff = 1.0 / (p.inv_mass[i] + p.inv_mass[j]);
      k.lever_i = p.radius[i];
      k.lever_j = p.radius[j];
      k.inv_mass_i = p.inv_mass[i];
      k.inv_mass_j = p.inv_mass[j];
      const Vec<Dim> vrel = (p.velocity[i] - p.velocity[j]) -
                            spin_cross(Spin<Dim>(p.radius[i] * p.spin[i] + p.radius[j] * p.spin[j]), k.n);
      k.vn = vrel.dot(k.n);
      k.vt = vrel - k.vn * k.n;
      if constexpr (Law::has_rolling) k.w_rel = p.spin[i] - p.spin[j];
      auto h = nl.history[q];
      Vec<Dim> f;
      Spin<Dim> ti, tj;
      law.template evaluate<false>(k, h, 0.0, tally, f, ti, tj);
      add(p.position[i][v] - dvec[v], p.position[i][v], dvec[v] >= 0.0 ? f[v] : -f[v]);
    }
  }
  const Law& wl = sys.wall_law();
  for (std::size_t i = 0; i + 1 < nl.wall_offset.size() && i < p.size(); ++i)
    for (std::uint32_t q = nl.wall_offset[i]; q < nl.wall_offset[i + 1]; ++q) {
      Vec<Dim> nrm = Vec<Dim>::Zero();
      const double gap = sys.walls()[nl.wall_index[q]].gap(p.position[i], nrm);
      if (gap >= p.radius[i]) continue;
      k.n = nrm;
      k.overlap = p.radius[i] - gap;
      k.r_eff = p.radius[i];
      k.m_eff = p.mass[i];
      k.lever_i = p.radius[i];
      k.lever_j = 0.0;
      k.inv_mass_i = p.inv_mass[i];
      k.inv_mass_j = 0.0;
      const Vec<Dim> vrel = p.velocity[i] - spin_cross(Spin<Dim>(p.radius[i] * p.spin[i]), k.n);
      k.vn = vrel.dot(k.n);
      k.vt = vrel - k.vn * k.n;
      if constexpr (Law::has_rolling) k.w_rel = p.spin[i];
      auto h = nl.wall_history[q];
      Vec<Dim> f;
      Spin<Dim> ti, tj;
      wl.template evaluate<false>(k, h, 0.0, tally, f, ti, tj);
      add(p.position[i][v] - gap * nrm[v], p.position[i][v], nrm[v] >= 0.0 ? f[v] : -f[v]);
    }
  for (std::size_t k2 = 0; k2 < s.size(); ++k2) s[k2] /= area * (z[k2 + 1] - z[k2]);
  return s;
}

// --------------------------------------------------------------- column ----

struct ColumnSetup {
  double d = 3e-3;          // mean grain diameter (m), polydisperse +/- 10%
  double side = 6.0;        // periodic footprint side / d (3D: side x side)
  double height = 20.0;     // bed height / d
  double kn = 2e3;          // N/m (soft; static overlap at the floor ~ 2e-3 d for 20 d)
  double mu = 0.5;          // Table 5.1
  double drop = 0.5;        // the settled bed is lifted by this / d and dropped (energy check)
  double settle_time = 0.4; // s after the drop
  double slice = 2.0;       // stress slice thickness / d
  std::uint64_t seed = 1;
};

struct ColumnResult {
  std::vector<double> z, sigma, sigma_theory;  // slice centres (m), Love stress, Fig. 7.6a (Pa)
  double porosity = 0.0;    // interior, measured from the grains' volumes
  double surface = 0.0;     // h_s (m): mean top of the highest grain per d-wide column
  double external_work = 0.0;    // J, gravity's work during the drop, from the ledger
  double potential_drop = 0.0;   // J, -Delta(potential energy)
  double balance_drift = 0.0;    // J, change of kinetic + elastic + dissipated - work
  double dissipated = 0.0;       // J
  std::size_t grains = 0;
};

/// A settled column of spheres, periodic in x and y, on a frictional floor (no side walls, so
/// no Janssen arching): the vertical stress against sigma_z = rho_s g (1 - n)(h_s - z) (Fig. 7.6a)
/// and the energy balance of dropping the bed onto the floor with energy tracking on.
inline ColumnResult settle_column(const ColumnSetup& c) {
  using VecD = Vec<3>;
  const double d = c.d, L = c.side * d;
  LinearLaw<3> law;
  law.normal.kn = c.kn;
  law.tangential.ks = c.kn;
  law.tangential.mu = c.mu;
  law.normal.damping = ViscousDamping::restitution(0.5);
  SystemSettings settings;
  settings.threads = 1;
  settings.skin = 0.1 * d;
  settings.local_damping = 0.1;  // Table 5.1
  const VecD lo = VecD::Zero(), hi(L, L, 3.0 * c.height * d);
  System<3> sys(law, law, Domain<3>::box(lo, hi, {true, true, false}), settings);
  sys.add_wall(Wall<3>::plane(lo, VecD::UnitZ()));
  PackingSpec<3> spec;
  spec.lo = lo;
  spec.hi = VecD(L, L, c.height * d);
  spec.target_porosity = 0.4;
  spec.seed = c.seed;
  pack_layers(sys, spec, GrainSizeDistribution::uniform(0.9 * d, 1.1 * d));
  ColumnResult r;
  r.grains = sys.size();
  // drop: lift every grain, start the ledger, let the bed fall and settle
  for (auto& x : sys.particles().position) x.z() += c.drop * d;
  for (auto& v : sys.particles().velocity) v.setZero();
  sys.structure_changed();
  SystemSettings tracked = settings;
  tracked.track_energy = true;
  sys.set_settings(tracked);
  sys.set_time_step(sys.auto_time_step());
  Gravity<3> gravity;
  const double pe0 = gravity.potential_energy(sys.particles());
  sys.run(1, gravity);
  sys.reset_energy_ledger();
  sys.run(1, gravity);
  const double pe1 = gravity.potential_energy(sys.particles());
  const double b0 = sys.energy().balance();
  sys.run(static_cast<std::size_t>(c.settle_time / sys.time_step()), gravity);
  const Energy e = sys.energy();
  r.balance_drift = e.balance() - b0;
  r.external_work = e.external_work;
  r.dissipated = e.dissipated();
  r.potential_drop = pe1 - gravity.potential_energy(sys.particles());
  (void)pe0;
  // surface and porosity
  const auto& p = sys.particles();
  const int nb = static_cast<int>(std::floor(c.side));
  std::vector<double> top(static_cast<std::size_t>(nb * nb), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int bx = std::clamp(static_cast<int>(p.position[i].x() / L * nb), 0, nb - 1);
    const int by = std::clamp(static_cast<int>(p.position[i].y() / L * nb), 0, nb - 1);
    double& t = top[static_cast<std::size_t>(bx * nb + by)];
    t = std::max(t, p.position[i].z() + p.radius[i]);
  }
  r.surface = std::accumulate(top.begin(), top.end(), 0.0) / static_cast<double>(top.size());
  r.porosity = measured_porosity(sys, lo, hi, d, r.surface - 2.0 * d);
  // stress in slices from the floor to the surface
  std::vector<double> z;
  for (double zz = 0.0; zz < r.surface - 0.5 * c.slice * d; zz += c.slice * d) z.push_back(zz);
  z.push_back(r.surface);
  r.sigma = vertical_stress(sys, z, L * L);
  for (std::size_t k = 0; k + 1 < z.size(); ++k) {
    const double zm = 0.5 * (z[k] + z[k + 1]);
    r.z.push_back(zm);
    r.sigma_theory.push_back(2650.0 * constants::gravity * (1.0 - r.porosity) * (r.surface - zm));
  }
  return r;
}

// ----------------------------------------------------------------- heap ----

/// Angle (deg) of a heap's flanks from its surface profile: the top of the highest grain in
/// columns of width `bin` along x, least-squares lines fitted on each flank between
/// `lo_frac` and `hi_frac` of the peak height; returns the mean of the two flanks.
template <int Dim>
double heap_angle_deg(const Particles<Dim>& p, double x0, double x1, double bin, double lo_frac = 0.2,
                      double hi_frac = 0.8, double* left = nullptr, double* right = nullptr) {
  constexpr int v = Dim - 1;
  const std::size_t nb = static_cast<std::size_t>(std::ceil((x1 - x0) / bin));
  std::vector<double> top(nb, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.position[i][0];
    if (x < x0 || x >= x1) continue;
    const std::size_t b = std::min(nb - 1, static_cast<std::size_t>((x - x0) / bin));
    top[b] = std::max(top[b], p.position[i][v] + p.radius[i]);
  }
  const std::size_t peak = static_cast<std::size_t>(std::max_element(top.begin(), top.end()) - top.begin());
  const double H = top[peak];
  auto flank = [&](bool left_side) {
    std::vector<double> xs, ys;
    for (std::size_t b = 0; b < nb; ++b) {
      if (left_side ? b > peak : b < peak) continue;
      if (top[b] >= lo_frac * H && top[b] <= hi_frac * H) {
        xs.push_back(x0 + (b + 0.5) * bin);
        ys.push_back(top[b]);
      }
    }
    const double sl = slope(xs, ys, -1e9, 1e9);
    return std::atan(std::abs(sl)) * 180.0 / constants::pi;
  };
  const double a = flank(true), b = flank(false);
  if (left) *left = a;
  if (right) *right = b;
  return 0.5 * (a + b);
}

struct HeapSetup {
  double d = 3e-3;                 // mean grain diameter (m), polydisperse +/- 10%
  double base = 24.0;              // rough base length / d (fixed grains; grains fall off its ends)
  double depth = 4.0;              // periodic depth / d (quasi-2D heap, spheres)
  double kn = 2e3;                 // N/m
  double mu = 0.5;                 // Coulomb, Table 5.1
  double mu_r = 0.1;               // EPSD rolling friction (Ai et al. 2011, type C)
  double restitution = 0.5;
  double pour_rate = 400.0;        // grains per second
  double pour_time = 2.0;          // s
  double settle_time = 0.5;        // s after the pour
  std::uint64_t seed = 1;
};

struct HeapResult {
  double angle = 0.0, left = 0.0, right = 0.0;  // deg
  double height = 0.0;             // m, peak
  std::size_t grains = 0;          // on the heap at the end
  std::size_t poured = 0;
};

/// Pours grains from a narrow stream onto a base of fixed grains (length `base`, periodic in y)
/// with the EPSD rolling law; grains rolling off the base fall through an open plane below it
/// (an orifice covering the whole plane) and are removed. Returns the flanks' mean angle.
inline HeapResult pour_heap(const HeapSetup& h) {
  using VecD = Vec<3>;
  const double d = h.d;
  LinearRollingLaw<3> law;
  law.normal.kn = h.kn;
  law.tangential.ks = h.kn;
  law.tangential.mu = h.mu;
  law.normal.damping = ViscousDamping::restitution(h.restitution);
  law.rolling.mu_r = h.mu_r;
  SystemSettings settings;
  settings.threads = 1;
  settings.local_damping = 0.0;
  settings.skin = 0.1 * d;
  const double L = h.base * d, Ly = h.depth * d;
  Domain<3> dom = Domain<3>::box(VecD(-2.0 * L, 0.0, -10.0 * d), VecD(3.0 * L, Ly, 100.0 * d), {false, true, false});
  System<3, LinearRollingLaw<3>> sys(law, law, dom, settings);
  // the open plane below the base: every grain crossing it is removed
  sys.add_wall(Wall<3>::floor_with_orifice(-4.0 * d, VecD(0.5 * L, 0.5 * Ly, 0.0), Defect{DefectShape::square, 20.0 * L}));
  std::mt19937_64 rng(h.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto diameter = [&] { return d * (0.9 + 0.2 * u(rng)); };
  // rough base: a layer of fixed grains at random heights within d/4 on a square lattice
  const int nx = static_cast<int>(std::floor(h.base)), ny = static_cast<int>(std::floor(h.depth));
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const double di = 0.9 * d;
      sys.add_grain(VecD((i + 0.5) * L / nx, (j + 0.5) * Ly / ny, 0.25 * d * u(rng)), 0.5 * di, 2650.0);
      sys.particles().fix(sys.size() - 1);
    }
  Gravity<3> gravity;
  HeapResult r;
  const double batch_dt = 0.02;
  const std::size_t per_batch = static_cast<std::size_t>(std::max(1.0, std::round(h.pour_rate * batch_dt)));
  const double pitch = 1.15 * d;
  const int ny_sites = static_cast<int>(std::floor(Ly / pitch));
  require(per_batch <= static_cast<std::size_t>(3 * ny_sites), "pour_heap: pour rate too high for the stream's lattice");
  double t_next = 0.0;
  bool dt_set = false;
  const double t_end = h.pour_time + h.settle_time;
  while (true) {
    if (sys.time() >= t_next && sys.time() < h.pour_time) {
      // a batch: grains on random sites of a 3 x m lattice (pitch 1.15 d) 16 d above the base
      // centre, falling at 0.3 m/s; the last batch has fallen ~3 d by then (no overlaps)
      std::vector<int> sites(static_cast<std::size_t>(3 * ny_sites));
      std::iota(sites.begin(), sites.end(), 0);
      std::shuffle(sites.begin(), sites.end(), rng);
      for (std::size_t k = 0; k < per_batch; ++k) {
        const int site = sites[k];
        const double x = 0.5 * L + (site % 3 - 1) * pitch;
        const double y = (site / 3 + 0.5) * pitch;
        sys.add_grain(VecD(x, y, 16.0 * d), 0.5 * diameter(), 2650.0, VecD(0.0, 0.0, -0.3));
        ++r.poured;
      }
      t_next += batch_dt;
    }
    if (!dt_set) {  // from the smallest grain the pour can bring (0.9 d)
      sys.set_time_step(0.99 * default_time_step_safety * stability_limit(2650.0 * sphere_volume(0.45 * d), sys.max_stiffness()));
      dt_set = true;
    }
    if (sys.time() >= t_end) break;
    sys.run(static_cast<std::size_t>(std::max(1.0, std::round(0.005 / sys.time_step()))), gravity);
  }
  // measure: mobile grains' profile
  Particles<3> mobile;
  const auto& p = sys.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.inv_mass[i] > 0.0) mobile.add(p.position[i], p.radius[i], 2650.0);
  r.grains = mobile.size();
  double left = 0, right = 0;
  r.angle = heap_angle_deg<3>(mobile, 0.0, L, d, 0.2, 0.8, &left, &right);
  r.left = left;
  r.right = right;
  for (std::size_t i = 0; i < mobile.size(); ++i) r.height = std::max(r.height, mobile.position[i][2] + mobile.radius[i]);
  return r;
}


}  // namespace sinkhole::validation
