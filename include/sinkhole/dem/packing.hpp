#pragma once
// Layer-by-layer generation of a granular bed at a target porosity, then settling under gravity
// (thesis Sec. 7.3.2: "the model was generated layer by layer to avoid the unbalanced force",
// porosity 0.4, Table 7.1; the experiments placed the sand layer by layer at n = 0.4, Sec. 3.2).
//
//   dem::System<3> sys(law, law, dem::Domain<3>::box(lo, hi, {true, true, false}), settings);
//   sys.add_wall(dem::Wall<3>::plane(lo, Vec<3>::UnitZ()));                 // floor
//   dem::PackingSpec<3> spec;  spec.lo = lo;  spec.hi = {Lx, Ly, bed_height};
//   spec.target_porosity = 0.4;  spec.seed = 7;
//   auto gsd = dem::GrainSizeDistribution::table({1.0e-3, 1.5e-3, 2.0e-3}, {0, 60, 100});
//   dem::PackingReport r = dem::pack_layers(sys, spec, gsd);   // r.achieved_porosity, ...
//
// The method (PFC's radius expansion, applied one layer at a time):
//  1. the bed [lo, hi] is cut into horizontal layers of `layer_thickness` (default 5 d_max);
//  2. for each layer, grains are drawn from the size distribution (std::mt19937_64 seeded by
//     `seed`: same seed, same bed, bit for bit) until the solid volume below the layer's top is
//     (1 - n) times the free volume there (the volume minus what walls such as a pipe occupy,
//     measured by deterministic Monte Carlo), counting the parts of the grains already placed
//     that reach into the layer;
//  3. they are placed at random, at `initial_radius_fraction` of their size, avoiding overlaps
//     where `placement_attempts` allow (an overlap left over is harmless: see 5; a grain whose
//     every try cut into a wall, e.g. fell inside a pipe, is left out);
//  4. a temporary lid closes the layer; the grains below are held fixed; the grains grow to full
//     size in `expansion_stages` stages with contact friction `deposition_friction` (0 lets them
//     rearrange to the target, which lies below random close packing for n > 0.36 in 3D), under
//     gravity, then relax until their kinetic energy is small;
//  5. overlaps are relaxed without explosion: every packing step caps grain speeds at the
//     smaller of `max_speed_fraction` x skin / dt (no grain crosses the skin in a step) and
//     `max_speed_froude` x sqrt(g d_max) (no grain is thrown far), and PFC local damping is at
//     least `min_local_damping`;
//  6. after the last layer, the lid goes, every grain is released, the law's own friction is
//     restored and the bed settles under gravity until the kinetic energy falls below
//     `kinetic_energy_tolerance` x N m g d (per-grain scale) or `max_settle_steps` pass.
// The achieved porosity is measured exactly (sphere / disk volume between two horizontal planes)
// over the whole bed [lo, hi] (it differs from the target by the settling's compaction) and over
// the interior, one d_max away from the floor and two from the surface (denser than the whole:
// the walls loosen the grains next to them), and reported.
// Porosity in 2D is areal (disk area over region area); convert to a 3D porosity in the caller
// (the coupling's voidage relation) when a 3D target is meant.
//
// The system's walls stay as the caller made them; pack with the defect closed (a pipe without
// a defect, swapped for the defective pipe afterwards, as the experiments' rubber strip did).
// Grains eroded while packing are counted in the report.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "../core/constants.hpp"
#include "../core/error.hpp"
#include "../core/vec.hpp"
#include "domain.hpp"
#include "effects.hpp"
#include "particles.hpp"
#include "system.hpp"
#include "walls/wall.hpp"

namespace sinkhole::dem {

/// How a size table's percent passing is counted: by mass (a sieve analysis, ASTM D422, as the
/// thesis's Fig. 3.2 and 7.5) or by number of grains.
enum class SizeBasis { mass, number };

/// A grain-size distribution: one size, diameters uniform in [d_min, d_max] (by number), or a
/// table of diameters and percent passing (interpolated linearly in log d, as sieve curves are
/// drawn), by mass or by number.
class GrainSizeDistribution {
public:
  /// All grains of one diameter (m).
  static GrainSizeDistribution monodisperse(double diameter) {
    require(std::isfinite(diameter) && diameter > 0.0,
            "GrainSizeDistribution::monodisperse: diameter must be positive, got " + std::to_string(diameter));
    GrainSizeDistribution g;
    g.d_ = {diameter, diameter};
    g.p_ = {0.0, 100.0};
    g.kind_ = Kind::single;
    g.basis_ = SizeBasis::number;
    return g;
  }
  /// Diameters uniformly distributed (by number) in [d_min, d_max] (m).
  static GrainSizeDistribution uniform(double d_min, double d_max) {
    require(std::isfinite(d_min) && d_min > 0.0, "GrainSizeDistribution::uniform: d_min must be positive");
    require(std::isfinite(d_max) && d_max >= d_min, "GrainSizeDistribution::uniform: d_max must be >= d_min");
    if (d_max == d_min) return monodisperse(d_min);
    GrainSizeDistribution g;
    g.d_ = {d_min, d_max};
    g.p_ = {0.0, 100.0};
    g.kind_ = Kind::uniform;
    g.basis_ = SizeBasis::number;
    return g;
  }
  /// A table: diameters (m, strictly increasing) and percent passing (non-decreasing, from 0 at
  /// the first diameter to 100 at the last), e.g. read off Fig. 3.2 or Fig. 7.5.
  static GrainSizeDistribution table(std::vector<double> diameters, std::vector<double> percent_passing,
                                     SizeBasis basis = SizeBasis::mass) {
    require(diameters.size() >= 2, "GrainSizeDistribution::table: need at least two sizes");
    require(diameters.size() == percent_passing.size(),
            "GrainSizeDistribution::table: " + std::to_string(diameters.size()) + " sizes but " +
                std::to_string(percent_passing.size()) + " percent-passing values");
    for (std::size_t k = 0; k < diameters.size(); ++k) {
      require(std::isfinite(diameters[k]) && diameters[k] > 0.0,
              "GrainSizeDistribution::table: size " + std::to_string(k) + " must be positive");
      require(std::isfinite(percent_passing[k]) && percent_passing[k] >= 0.0 && percent_passing[k] <= 100.0,
              "GrainSizeDistribution::table: percent passing " + std::to_string(k) + " must be in [0, 100]");
      if (k > 0) {
        require(diameters[k] > diameters[k - 1],
                "GrainSizeDistribution::table: sizes must increase (size " + std::to_string(k) + ")");
        require(percent_passing[k] >= percent_passing[k - 1],
                "GrainSizeDistribution::table: percent passing must not decrease (entry " + std::to_string(k) + ")");
      }
    }
    require(percent_passing.front() == 0.0, "GrainSizeDistribution::table: percent passing must start at 0");
    require(percent_passing.back() == 100.0, "GrainSizeDistribution::table: percent passing must end at 100");
    GrainSizeDistribution g;
    g.d_ = std::move(diameters);
    g.p_ = std::move(percent_passing);
    g.kind_ = Kind::table;
    g.basis_ = basis;
    return g;
  }

  double d_min() const { return d_.front(); }
  double d_max() const { return d_.back(); }
  SizeBasis basis() const { return basis_; }
  /// Diameter at `percent` passing in the distribution's own basis (d50 = diameter_at(50)).
  double diameter_at(double percent) const {
    require(percent >= 0.0 && percent <= 100.0, "GrainSizeDistribution::diameter_at: percent must be in [0, 100]");
    if (kind_ == Kind::single) return d_.front();
    if (kind_ == Kind::uniform) return d_[0] + (d_[1] - d_[0]) * percent / 100.0;
    for (std::size_t k = 1; k < d_.size(); ++k)
      if (percent <= p_[k]) {
        if (p_[k] == p_[k - 1]) return d_[k - 1];
        const double t = (percent - p_[k - 1]) / (p_[k] - p_[k - 1]);
        return std::exp(std::log(d_[k - 1]) + t * (std::log(d_[k]) - std::log(d_[k - 1])));
      }
    return d_.back();
  }
  /// Percent passing at diameter d (the distribution's basis).
  double percent_passing(double d) const {
    if (d <= d_.front()) return kind_ == Kind::single && d >= d_.front() ? 100.0 : 0.0;
    if (d >= d_.back()) return 100.0;
    if (kind_ == Kind::uniform) return 100.0 * (d - d_[0]) / (d_[1] - d_[0]);
    for (std::size_t k = 1; k < d_.size(); ++k)
      if (d <= d_[k]) {
        const double t = (std::log(d) - std::log(d_[k - 1])) / (std::log(d_[k]) - std::log(d_[k - 1]));
        return p_[k - 1] + t * (p_[k] - p_[k - 1]);
      }
    return 100.0;
  }

  /// One diameter (m). A mass-basis table is sampled by number: a diameter drawn from the mass
  /// distribution is kept with probability (d_min/d)^3, so that the grains' mass fractions
  /// follow the table.
  double sample(std::mt19937_64& rng) const {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    if (kind_ == Kind::single) return d_.front();
    if (kind_ == Kind::uniform) return d_[0] + (d_[1] - d_[0]) * u(rng);
    for (int attempt = 0; attempt < 1000000; ++attempt) {
      const double d = diameter_at(100.0 * u(rng));
      if (basis_ == SizeBasis::number) return d;
      const double q = d_.front() / d;
      if (u(rng) < q * q * q) return d;
    }
    throw Error("GrainSizeDistribution::sample: rejection sampling did not converge (sizes span too wide)");
  }

private:
  enum class Kind { single, uniform, table };
  std::vector<double> d_{1.0e-3, 1.0e-3};
  std::vector<double> p_{0.0, 100.0};
  Kind kind_ = Kind::single;
  SizeBasis basis_ = SizeBasis::number;
};

/// What to generate. The bed fills [lo, hi]: the horizontal extent and, vertically, from the
/// floor lo[v] to the bed top hi[v]. Horizontal directions that the system's Domain makes
/// periodic must match the domain's bounds.
template <int Dim>
struct PackingSpec {
  Vec<Dim> lo = Vec<Dim>::Zero();
  Vec<Dim> hi = Vec<Dim>::Zero();
  double target_porosity = 0.4;      // Sec. 7.3.2, Table 7.1 (areal in 2D)
  double density = 2650.0;           // grain density (kg/m^3)
  std::uint64_t seed = 1;            // std::mt19937_64 seed
  double layer_thickness = 0.0;      // m; 0 = 5 d_max
  GrainTag tag = GrainTag::original;
  double initial_radius_fraction = 0.7;
  int placement_attempts = 40;
  int expansion_stages = 6;
  std::size_t steps_per_stage = 300;
  std::size_t max_layer_relax_steps = 3000;
  double deposition_friction = 0.0;  // contact friction while a layer grows (law's mu restored after)
  double min_local_damping = 0.3;    // PFC local damping used while packing (at least)
  double max_time_step_safety = default_time_step_safety;  // the packer steps at no more than this (or the
                                      // system's smaller) safety x sqrt(m_min/k_max): growing grains overlap hard,
                                      // and at 0.5 a settling guo-run4 bed shot a grain out at 53 m/s
  double max_speed_fraction = 0.25;  // speed cap while packing: the smaller of this x skin / dt
  double max_speed_froude = 2.0;     // and this x sqrt(g d_max) (a grain falling ~2 diameters)
  double kinetic_energy_tolerance = 1e-5;  // x N m_mean g d_mean
  std::size_t max_settle_steps = 50000;
  std::size_t check_every = 100;     // steps between kinetic-energy checks
  int free_volume_samples = 20000;   // Monte Carlo points per layer when walls cut into it
};

/// What was generated.
struct PackingReport {
  std::size_t grains = 0;            // grains added
  std::size_t layers = 0;
  std::size_t lost = 0;              // grains eroded (passed a defect) while packing
  double solid_volume = 0.0;         // of the grains added (m^3; m^2 in 2D)
  double target_porosity = 0.0;
  double achieved_porosity = 0.0;    // whole bed: measured over [lo, hi] (floor to nominal top)
  double interior_porosity = 0.0;    // measured in [measure_lo, measure_hi], away from floor and surface
  double measure_lo = 0.0;           // heights of the interior measuring slab (m)
  double measure_hi = 0.0;
  double bed_top = 0.0;              // nominal bed top hi[v] (m)
  double surface = 0.0;              // mean height of the grains' tops in the top layer (m)
  std::size_t steps = 0;             // time steps taken in all
  std::size_t settle_steps = 0;      // of which in the final settling
  double kinetic_energy = 0.0;       // at the end (J)
  double kinetic_energy_threshold = 0.0;
  bool settled = false;              // kinetic energy fell below the threshold
};

// ---- measuring ----

/// Solid measure of a grain (sphere volume in 3D, disk area in 2D).
template <int Dim>
inline double grain_measure(double radius) {
  if constexpr (Dim == 3) return sphere_volume(radius);
  else return constants::pi * radius * radius;
}

/// The part of a grain of radius r centred at height zc lying between heights a < b (a sphere's
/// volume between two planes, a disk's area between two lines).
template <int Dim>
inline double grain_measure_between(double zc, double r, double a, double b) {
  const double lo = std::max(a, zc - r), hi = std::min(b, zc + r);
  if (hi <= lo) return 0.0;
  const double u0 = (lo - zc) / r, u1 = (hi - zc) / r;
  if constexpr (Dim == 3) {
    // integral of pi r^2 (1 - u^2) r du
    auto F = [](double u) { return u - u * u * u / 3.0; };
    return constants::pi * r * r * r * (F(u1) - F(u0));
  } else {
    // integral of 2 r sqrt(1 - u^2) r du
    auto F = [](double u) { return u * std::sqrt(std::max(0.0, 1.0 - u * u)) + std::asin(std::clamp(u, -1.0, 1.0)); };
    return r * r * (F(u1) - F(u0));
  }
}

namespace detail {
// Free fraction of the box [lo, hi] (points outside every wall) by deterministic Monte Carlo;
// 1 when no wall cuts into it.
template <int Dim>
double free_fraction(const WallSet<Dim>& walls, const Vec<Dim>& lo, const Vec<Dim>& hi, int samples,
                     std::uint64_t seed) {
  // Quick exit: test the box's corners and centre; planes bound a convex free region, so
  // if every corner is free of every plane, the box is free of planes. Pipes are sampled.
  bool need = false;
  for (const auto& w : walls)
    if (w.kind() == Wall<Dim>::Kind::pipe) need = true;
  if (!need) {
    for (int c = 0; c < (1 << Dim); ++c) {
      Vec<Dim> x;
      for (int a = 0; a < Dim; ++a) x[a] = (c >> a) & 1 ? hi[a] : lo[a];
      Vec<Dim> n;
      for (const auto& w : walls)
        if (w.gap(x, n) < -1e-12) need = true;
    }
  }
  if (!need) return 1.0;
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int inside = 0;
  for (int s = 0; s < samples; ++s) {
    Vec<Dim> x;
    for (int a = 0; a < Dim; ++a) x[a] = lo[a] + (hi[a] - lo[a]) * u(rng);
    bool ok = true;
    Vec<Dim> n;
    for (const auto& w : walls)
      if (w.gap(x, n) < 0.0) { ok = false; break; }
    inside += ok ? 1 : 0;
  }
  return static_cast<double>(inside) / samples;
}

// Caps speeds while packing (grains pushed apart by overlaps never cross the skin in a step).
struct SpeedCap {
  double v_max;
  template <class S>
  void post_step(S& s) {
    auto& p = s.particles();
    const double v2 = v_max * v_max;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double q = p.velocity[i].squaredNorm();
      if (q > v2) p.velocity[i] *= v_max / std::sqrt(q);
      if constexpr (S::dim == 2) {
        const double wmax = v_max / p.radius[i];
        if (std::abs(p.spin[i]) > wmax) p.spin[i] = std::copysign(wmax, p.spin[i]);
      } else {
        const double wmax = v_max / p.radius[i];
        const double w2 = p.spin[i].squaredNorm();
        if (w2 > wmax * wmax) p.spin[i] *= wmax / std::sqrt(w2);
      }
    }
  }
};

template <class Law>
double law_friction(const Law& law) {
  if constexpr (requires { law.tangential.mu; }) return law.tangential.mu;
  else return 0.0;
}
template <class Law>
void set_law_friction(Law& law, double mu) {
  if constexpr (requires { law.tangential.mu; }) law.tangential.mu = mu;
  else (void)law, (void)mu;
}
template <class Law>
void set_law_rolling(Law& law, double mu_r) {
  if constexpr (requires { law.rolling.mu_r; }) law.rolling.mu_r = mu_r;
  else (void)law, (void)mu_r;
}
template <class Law>
double law_rolling(const Law& law) {
  if constexpr (requires { law.rolling.mu_r; }) return law.rolling.mu_r;
  else return 0.0;
}

// Uniform hash grid over the horizontal extent of the region for the overlap checks of the
// placement (minimum image in periodic directions).
template <int Dim>
struct PlacementGrid {
  Vec<Dim> lo, hi, period;
  std::array<bool, Dim> periodic{};
  double cell = 1.0;
  std::array<int, Dim> n{};
  std::vector<std::vector<std::pair<Vec<Dim>, double>>> cells;

  void init(const Vec<Dim>& lo_, const Vec<Dim>& hi_, std::array<bool, Dim> per, double cell_size) {
    lo = lo_;
    hi = hi_;
    periodic = per;
    cell = cell_size;
    std::size_t total = 1;
    for (int a = 0; a < Dim; ++a) {
      n[a] = std::max(1, static_cast<int>(std::floor((hi[a] - lo[a]) / cell)));
      n[a] = std::min(n[a], 4096);
      period[a] = hi[a] - lo[a];
      total *= static_cast<std::size_t>(n[a]);
    }
    cells.assign(total, {});
  }
  std::array<int, Dim> coord(const Vec<Dim>& x) const {
    std::array<int, Dim> c{};
    for (int a = 0; a < Dim; ++a) {
      int k = static_cast<int>(std::floor((x[a] - lo[a]) / (hi[a] - lo[a]) * n[a]));
      if (periodic[a]) k = ((k % n[a]) + n[a]) % n[a];
      c[a] = std::clamp(k, 0, n[a] - 1);
    }
    return c;
  }
  std::size_t flat(const std::array<int, Dim>& c) const {
    std::size_t f = 0;
    for (int a = Dim - 1; a >= 0; --a) f = f * static_cast<std::size_t>(n[a]) + static_cast<std::size_t>(c[a]);
    return f;
  }
  void insert(const Vec<Dim>& x, double r) { cells[flat(coord(x))].emplace_back(x, r); }
  bool overlaps(const Vec<Dim>& x, double r) const {
    const auto c = coord(x);
    std::array<int, Dim> d{};
    for (int a = 0; a < Dim; ++a) d[a] = -1;
    for (;;) {
      std::array<int, Dim> q{};
      bool ok = true;
      for (int a = 0; a < Dim; ++a) {
        q[a] = c[a] + d[a];
        if (periodic[a]) q[a] = ((q[a] % n[a]) + n[a]) % n[a];
        else if (q[a] < 0 || q[a] >= n[a]) ok = false;
      }
      // with fewer than 3 cells in a periodic direction, neighbours repeat: harmless
      if (ok)
        for (const auto& [y, ry] : cells[flat(q)]) {
          Vec<Dim> s = x - y;
          for (int a = 0; a < Dim; ++a)
            if (periodic[a]) s[a] -= period[a] * std::nearbyint(s[a] / period[a]);
          const double rs = r + ry;
          if (s.squaredNorm() < rs * rs) return true;
        }
      int a = 0;
      while (a < Dim && ++d[a] > 1) { d[a] = -1; ++a; }
      if (a == Dim) break;
    }
    return false;
  }
};
}  // namespace detail

/// Solid fraction measured between heights a < b over the horizontal extent [lo, hi] of the
/// spec: the grains' solid measure in the slab over the slab's free measure (outside walls).
template <int Dim, class Law>
double measured_porosity(const System<Dim, Law>& sys, const Vec<Dim>& lo, const Vec<Dim>& hi, double a, double b,
                         int samples = 20000) {
  require(b > a, "measured_porosity: the slab needs b > a");
  constexpr int v = vertical_axis<Dim>;
  const auto& p = sys.particles();
  double solid = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    bool inside = true;
    for (int k = 0; k < Dim - 1; ++k)
      if (!sys.domain().periodic[k] && (p.position[i][k] < lo[k] || p.position[i][k] > hi[k])) inside = false;
    if (inside) solid += grain_measure_between<Dim>(p.position[i][v], p.radius[i], a, b);
  }
  Vec<Dim> slo = lo, shi = hi;
  slo[v] = a;
  shi[v] = b;
  double vol = 1.0;
  for (int k = 0; k < Dim; ++k) vol *= shi[k] - slo[k];
  vol *= detail::free_fraction(sys.walls(), slo, shi, samples, 12345);
  require(vol > 0.0, "measured_porosity: the slab has no free volume");
  return 1.0 - solid / vol;
}

/// Generates the bed of `spec` in `sys` layer by layer and settles it (see the top of this file).
template <int Dim, class Law>
PackingReport pack_layers(System<Dim, Law>& sys, const PackingSpec<Dim>& spec, const GrainSizeDistribution& gsd) {
  using VecD = Vec<Dim>;
  constexpr int v = vertical_axis<Dim>;
  for (int k = 0; k < Dim; ++k)
    require(spec.hi[k] > spec.lo[k], "pack_layers: the region needs hi > lo in direction " + std::to_string(k));
  require(spec.target_porosity > 0.0 && spec.target_porosity < 1.0,
          "pack_layers: target porosity must be in (0, 1), got " + std::to_string(spec.target_porosity));
  require(spec.density > 0.0 && std::isfinite(spec.density), "pack_layers: density must be positive");
  require(spec.initial_radius_fraction > 0.0 && spec.initial_radius_fraction <= 1.0,
          "pack_layers: initial radius fraction must be in (0, 1]");
  require(spec.expansion_stages >= 1, "pack_layers: need at least one expansion stage");
  require(spec.deposition_friction >= 0.0, "pack_layers: deposition friction must be >= 0");
  require(spec.max_time_step_safety > 0.0 && spec.max_time_step_safety <= 1.0,
          "pack_layers: max_time_step_safety must lie in (0, 1]");
  require(spec.max_speed_fraction > 0.0 && spec.max_speed_fraction < 1.0,
          "pack_layers: speed cap fraction must be in (0, 1)");
  require(spec.max_speed_froude > 0.0, "pack_layers: the Froude speed cap must be positive");
  require(spec.kinetic_energy_tolerance > 0.0, "pack_layers: kinetic energy tolerance must be positive");
  const Domain<Dim>& dom = sys.domain();
  std::array<bool, Dim> per{};
  for (int k = 0; k < Dim - 1; ++k) {
    per[k] = dom.periodic[k];
    if (per[k])
      require(std::abs(dom.lo[k] - spec.lo[k]) < 1e-12 && std::abs(dom.hi[k] - spec.hi[k]) < 1e-12,
              "pack_layers: the region must span the periodic direction " + std::to_string(k) + " of the domain");
  }
  require(!dom.periodic[v], "pack_layers: the vertical direction cannot be periodic");

  const double dmax = gsd.d_max();
  const double t_layer = spec.layer_thickness > 0.0 ? spec.layer_thickness : 5.0 * dmax;
  const double height = spec.hi[v] - spec.lo[v];
  const std::size_t n_layers = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(height / t_layer - 1e-9)));

  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  PackingReport rep;
  rep.target_porosity = spec.target_porosity;
  rep.bed_top = spec.hi[v];
  rep.layers = n_layers;

  // packing settings: stronger local damping; the caller's are restored at the end
  const SystemSettings user_settings = sys.settings();
  SystemSettings ps = user_settings;
  ps.local_damping = std::max(ps.local_damping, spec.min_local_damping);
  ps.track_energy = false;
  sys.set_settings(ps);
  Law law = sys.law(), wall_law = sys.wall_law();
  const double mu = detail::law_friction(law), mu_w = detail::law_friction(wall_law);
  const double mur = detail::law_rolling(law), mur_w = detail::law_rolling(wall_law);
  const std::size_t eroded_before = sys.erosion_log().size();
  const std::size_t n_user_walls = sys.walls().size();
  const std::size_t n_before = sys.size();
  Gravity<Dim> gravity;

  std::vector<double> full_radius;  // by grain id (0: not growing)
  std::vector<GrainId> fixed_ids;   // grains this function fixed

  auto remove_lid = [&]() {
    if (sys.walls().size() > n_user_walls) {
      WallSet<Dim> kept;
      for (std::size_t w = 0; w < n_user_walls; ++w) kept.add(sys.walls()[w]);
      sys.walls() = kept;
    }
  };
  // dt = min(the caller's dt, auto_time_step() capped at max_time_step_safety) over the grains movable now
  auto safe_time_step = [&]() {
    const double a = std::min(sys.auto_time_step(), sys.auto_time_step(spec.max_time_step_safety));
    sys.set_time_step(sys.time_step() > 0.0 ? std::min(sys.time_step(), a) : a);
  };
  auto speed_cap = [&]() {
    return detail::SpeedCap{std::min(spec.max_speed_fraction * ps.skin / sys.time_step(),
                                     spec.max_speed_froude * std::sqrt(constants::gravity * dmax))};
  };
  auto kinetic = [&]() {
    double e = 0.0;
    const auto& p = sys.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.inv_mass[i] > 0.0) e += 0.5 * p.mass[i] * p.velocity[i].squaredNorm() + 0.5 * p.inertia[i] * spin_norm2(p.spin[i]);
    return e;
  };

  double free_below = 0.0;  // free volume of [lo, zb] so far
  for (std::size_t layer = 0; layer < n_layers; ++layer) {
    const double za = spec.lo[v] + static_cast<double>(layer) * t_layer;
    const double zb = std::min(spec.hi[v], za + t_layer);
    VecD llo = spec.lo, lhi = spec.hi;
    llo[v] = za;
    lhi[v] = zb;
    double vol = 1.0;
    for (int k = 0; k < Dim; ++k) vol *= lhi[k] - llo[k];
    vol *= detail::free_fraction(sys.walls(), llo, lhi, spec.free_volume_samples, spec.seed + layer);
    free_below += vol;
    // cumulative balance: the solid wanted in [lo, zb] minus what the grains already there
    // hold in it (they fill the pockets of the layer below's surface)
    double present = 0.0;
    {
      const auto& p = sys.particles();
      for (std::size_t i = 0; i < p.size(); ++i)
        present += grain_measure_between<Dim>(p.position[i][v], p.radius[i], spec.lo[v], zb);
    }
    const double target_solid = (1.0 - spec.target_porosity) * free_below - present;

    // 2. sizes
    std::vector<double> radii;
    double solid = 0.0;
    for (;;) {
      const double d = gsd.sample(rng);
      const double m = grain_measure<Dim>(0.5 * d);
      if (solid + 0.5 * m > target_solid) break;
      radii.push_back(0.5 * d);
      solid += m;
    }

    // 3. placement at reduced size
    detail::PlacementGrid<Dim> grid;
    VecD glo = spec.lo, ghi = spec.hi;
    glo[v] = za - dmax;
    ghi[v] = zb + dmax;
    grid.init(glo, ghi, per, dmax);
    {
      const auto& p = sys.particles();
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.position[i][v] + p.radius[i] > za - dmax && p.position[i][v] - p.radius[i] < zb)
          grid.insert(p.position[i], p.radius[i]);
    }
    const double s0 = spec.initial_radius_fraction;
    full_radius.resize(sys.particles().id_bound() + radii.size(), 0.0);
    std::vector<std::pair<VecD, double>> placed;
    placed.reserve(radii.size());
    for (const double R : radii) {
      const double r = s0 * R;
      VecD x = VecD::Zero();
      bool in_wall = true;  // the last try lies inside a wall (a pipe): such a grain is not placed
      for (int attempt = 0; attempt < std::max(1, spec.placement_attempts); ++attempt) {
        for (int k = 0; k < Dim; ++k) {
          double a = spec.lo[k], b = spec.hi[k];
          if (k == v) { a = za; b = zb; }
          if (!per[k]) { a += R; b -= R; }
          if (b < a) a = b = 0.5 * (a + b);
          x[k] = a + (b - a) * u01(rng);
        }
        in_wall = false;
        VecD nrm;
        for (const auto& w : sys.walls())
          if (w.gap(x, nrm) < r) { in_wall = true; break; }
        if (!in_wall && !grid.overlaps(x, r)) break;
      }
      if (in_wall) continue;  // an overlap with a grain relaxes (5), one with a wall's inside does not
      grid.insert(x, r);
      placed.emplace_back(x, R);
    }

    // 4. fix the grains below, add the new ones at reduced size, close with a lid
    {
      auto& p = sys.particles();
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.inv_mass[i] > 0.0) {
          fixed_ids.push_back(p.id[i]);
          p.fix(i);
        }
    }
    for (const auto& [x, R] : placed) {
      const GrainId id = sys.add_grain(x, R, spec.density, VecD::Zero(), spec.tag);
      if (full_radius.size() <= id) full_radius.resize(id + 1, 0.0);
      full_radius[id] = R;
      rep.solid_volume += grain_measure<Dim>(R);
    }
    rep.grains += placed.size();
    {
      auto& p = sys.particles();
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.id[i] < full_radius.size() && full_radius[p.id[i]] > 0.0) p.radius[i] = s0 * full_radius[p.id[i]];
    }
    sys.add_wall(Wall<Dim>::plane(lhi, -VecD::Unit(v)));
    detail::set_law_friction(law, spec.deposition_friction);
    detail::set_law_friction(wall_law, std::min(spec.deposition_friction, mu_w));
    detail::set_law_rolling(law, 0.0);
    detail::set_law_rolling(wall_law, 0.0);
    sys.set_law(law);
    sys.set_wall_law(wall_law);
    sys.structure_changed();
    safe_time_step();
    auto cap = speed_cap();

    for (int stage = 1; stage <= spec.expansion_stages; ++stage) {
      const double s = s0 + (1.0 - s0) * static_cast<double>(stage) / spec.expansion_stages;
      auto& p = sys.particles();
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.id[i] < full_radius.size() && full_radius[p.id[i]] > 0.0) p.radius[i] = s * full_radius[p.id[i]];
      sys.structure_changed();
      sys.run(spec.steps_per_stage, gravity, cap);
      rep.steps += spec.steps_per_stage;
    }
    // relax the layer
    {
      double m_mean = 0.0, d_mean = 0.0;
      for (const auto& [x, R] : placed) {
        m_mean += spec.density * sphere_volume(R);
        d_mean += 2.0 * R;
      }
      const double nn = std::max<double>(1.0, static_cast<double>(placed.size()));
      const double thr = spec.kinetic_energy_tolerance * nn * (m_mean / nn) * constants::gravity * (d_mean / nn);
      for (std::size_t k = 0; k < spec.max_layer_relax_steps; k += spec.check_every) {
        sys.run(spec.check_every, gravity, cap);
        rep.steps += spec.check_every;
        if (kinetic() < thr) break;
      }
    }
    std::fill(full_radius.begin(), full_radius.end(), 0.0);
    remove_lid();
  }

  // 6. release, restore friction, settle
  {
    auto& p = sys.particles();
    std::vector<char> was_fixed(p.id_bound(), 0);
    for (GrainId id : fixed_ids) was_fixed[id] = 1;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (was_fixed[p.id[i]]) {
        p.inv_mass[i] = 1.0 / p.mass[i];
        p.inv_inertia[i] = 1.0 / p.inertia[i];
      }
  }
  detail::set_law_friction(law, mu);
  detail::set_law_friction(wall_law, mu_w);
  detail::set_law_rolling(law, mur);
  detail::set_law_rolling(wall_law, mur_w);
  sys.set_law(law);
  sys.set_wall_law(wall_law);
  sys.structure_changed();
  {
    const auto& p = sys.particles();
    double m_mean = 0.0, d_mean = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      m_mean += p.mass[i];
      d_mean += 2.0 * p.radius[i];
    }
    const double nn = std::max<double>(1.0, static_cast<double>(p.size()));
    rep.kinetic_energy_threshold = spec.kinetic_energy_tolerance * nn * (m_mean / nn) * constants::gravity * (d_mean / nn);
  }
  safe_time_step();
  auto cap = speed_cap();
  // a short warm-up so that a bed at rest (zero kinetic energy at release) is not taken as settled
  sys.run(spec.check_every, gravity, cap);
  rep.settle_steps += spec.check_every;
  while (rep.settle_steps < spec.max_settle_steps) {
    const double ke = kinetic();
    if (ke < rep.kinetic_energy_threshold) { rep.settled = true; break; }
    sys.run(spec.check_every, gravity, cap);
    rep.settle_steps += spec.check_every;
  }
  rep.kinetic_energy = kinetic();
  if (!rep.settled && rep.kinetic_energy < rep.kinetic_energy_threshold) rep.settled = true;
  rep.steps += rep.settle_steps;
  sys.set_settings(user_settings);
  rep.lost = sys.erosion_log().size() - eroded_before;

  // measure
  {
    const auto& p = sys.particles();
    // surface: mean over horizontal columns (d_max wide) of the highest grain top
    detail::PlacementGrid<Dim> cols;
    VecD clo = spec.lo, chi = spec.hi;
    clo[v] = 0.0;
    chi[v] = dmax;
    cols.init(clo, chi, per, dmax);
    std::vector<double> top(cols.cells.size(), -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < p.size(); ++i) {
      VecD x = p.position[i];
      x[v] = 0.5 * dmax;
      const std::size_t c = cols.flat(cols.coord(x));
      top[c] = std::max(top[c], p.position[i][v] + p.radius[i]);
    }
    double zs = 0.0;
    std::size_t ns = 0;
    for (double t : top)
      if (std::isfinite(t)) { zs += t; ++ns; }
    rep.surface = ns ? zs / static_cast<double>(ns) : spec.lo[v];
    double a = spec.lo[v] + dmax, b = std::min(spec.hi[v], rep.surface) - 2.0 * dmax;
    if (b <= a) { a = spec.lo[v]; b = std::max(spec.lo[v] + 1e-12, std::min(spec.hi[v], rep.surface)); }
    rep.measure_lo = a;
    rep.measure_hi = b;
    rep.interior_porosity = measured_porosity(sys, spec.lo, spec.hi, a, b, spec.free_volume_samples);
    rep.achieved_porosity = measured_porosity(sys, spec.lo, spec.hi, spec.lo[v], spec.hi[v], spec.free_volume_samples);
  }
  (void)n_before;
  return rep;
}

}  // namespace sinkhole::dem
