#pragma once
// SupplyLayer<Dim>: the 'supply layer' of Ch. 5 (Sec. 5.3, Fig. 5.2). Every grain lost at a
// defect (the System's erosion log) is re-inserted at the top of the model, tagged
// GrainTag::supplied, so that the bed keeps its height and the model reaches steady erosion; the
// tags let a snapshot show original vs supplied grains (the thesis's yellow / blue figures).
//
// The thesis replaces the whole top layer by an integral supply layer every 10,000 steps; here
// each lost grain is re-inserted individually (optionally batched every `every_steps` steps, or
// every `interval` seconds of simulated time, the thesis's procedure in time) into
// the insertion box [lo, hi] (the top of the model), at the first candidate point of a fixed
// Halton sequence (bases 2, 3, 5) where it overlaps no grain and no wall by more than
// `max_overlap` * radius (default 0: no overlap; in a wedge domain its images across the sides
// count too). Deterministic: the same run gives the same
// insertions. A grain that finds no free point in `attempts` candidates waits (pending()); nothing
// is lost. Then no grain is tried for `retry_steps` steps: the box is full until grains move on,
// and a crowded box tried every step cost 99% of a run (a guo-run4 bed whose inflow kept the top
// loose). The candidates are checked against the grains near the box only, binned once per
// insertion (cells of two largest radii): O(N + attempts) per insertion, not O(N attempts).
// Inserted at rest (velocity `initial_velocity`, default 0).
//
// Grain ledger (exact, integers): in domain + eroded = initial + supplied, see GrainLedger.
//
//   dem::SupplyLayer<3> supply({lo, hi});
//   sys.step(gravity, fluid, supply);       // post_step does the insertion
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "../core/error.hpp"
#include "neighbor/wedge.hpp"
#include "particles.hpp"

namespace sinkhole::dem {

template <int Dim>
struct SupplySettings {
  Vec<Dim> lo = Vec<Dim>::Zero();  // insertion box (m)
  Vec<Dim> hi = Vec<Dim>::Zero();
  double max_overlap = 0.0;        // allowed overlap as a fraction of the radius
  int attempts = 2000;             // candidates tried per grain per step
  std::size_t every_steps = 1;     // insert every N steps (1: at once)
  double interval = 0.0;           // or: insert the grains lost over each `interval` seconds at once (0: off)
  std::size_t retry_steps = 50;    // after a grain found no free point, wait this many steps
  Vec<Dim> initial_velocity = Vec<Dim>::Zero();
  bool enabled = true;

  void validate() const {
    for (int a = 0; a < Dim; ++a)
      require(hi[a] > lo[a], "SupplyLayer: the insertion box needs hi > lo on axis " + std::to_string(a));
    require(max_overlap >= 0.0 && max_overlap < 1.0, "SupplyLayer: max_overlap must be in [0, 1)");
    require(attempts >= 1, "SupplyLayer: attempts must be >= 1");
    require(every_steps >= 1, "SupplyLayer: every_steps must be >= 1");
    require(interval >= 0.0 && std::isfinite(interval), "SupplyLayer: interval must be finite and >= 0 s");
    require(retry_steps >= 1, "SupplyLayer: retry_steps must be >= 1");
  }
};

/// Grain counts and solid volumes: in_domain + eroded == initial + supplied.
struct GrainLedger {
  std::size_t initial = 0, supplied = 0, eroded = 0, in_domain = 0;
  double initial_volume = 0.0, supplied_volume = 0.0, eroded_volume = 0.0, domain_volume = 0.0;
  /// Count balance (exact).
  bool balanced() const { return in_domain + eroded == initial + supplied; }
  /// Relative volume imbalance |(domain + eroded) - (initial + supplied)| / (initial + supplied).
  double volume_error() const {
    const double ref = initial_volume + supplied_volume;
    return ref > 0 ? std::abs(domain_volume + eroded_volume - ref) / ref : 0.0;
  }
};

template <int Dim>
class SupplyLayer {
public:
  SupplyLayer() = default;
  explicit SupplyLayer(SupplySettings<Dim> s) : s_(s) { s_.validate(); }
  SupplyLayer(const Vec<Dim>& lo, const Vec<Dim>& hi) {
    s_.lo = lo;
    s_.hi = hi;
    s_.validate();
  }

  const SupplySettings<Dim>& settings() const { return s_; }
  void set_enabled(bool on) { s_.enabled = on; }

  /// Records the initial grains (call once before the run; otherwise the first post_step does).
  template <class S>
  void start(const S& s) {
    started_ = true;
    ledger_.initial = s.particles().size();
    ledger_.initial_volume = 0.0;
    for (double r : s.particles().radius) ledger_.initial_volume += sphere_volume(r);
    log_seen_ = s.erosion_log().size();
  }

  template <class S>
  void post_step(S& s) {
    if (!started_) {
      // grains eroded in this very first step were part of the initial set
      started_ = true;
      ledger_.initial = s.particles().size() + s.erosion_log().size();
      ledger_.initial_volume = 0.0;
      for (double r : s.particles().radius) ledger_.initial_volume += sphere_volume(r);
      for (const auto& e : s.erosion_log()) ledger_.initial_volume += e.volume;
    }
    const auto& log = s.erosion_log();
    for (std::size_t k = log_seen_; k < log.size(); ++k) {
      if (pending_.empty()) first_lost_ = s.time();
      pending_.push_back({log[k].radius, log[k].mass / log[k].volume});
      ledger_.eroded += 1;
      ledger_.eroded_volume += log[k].volume;
    }
    log_seen_ = log.size();
    if (!s_.enabled || pending_.empty() || (s.step_count() % s_.every_steps) != 0 || s.step_count() < retry_at_) return;
    if (s_.interval > 0.0) {  // the grains lost in [k, k + 1) intervals go in at (k + 1) intervals
      const double due = (std::floor(first_lost_ / s_.interval) + 1.0) * s_.interval;
      if (s.time() < due) return;
    }
    Obstacles near(s, s_, pending_);
    std::vector<Lost> waiting;
    for (const auto& g : pending_) {
      Vec<Dim> x;
      if (waiting.empty() && find_spot(s, near, g.radius, x)) {
        s.add_grain(x, g.radius, g.density, s_.initial_velocity, GrainTag::supplied);
        near.add(x, g.radius);
        ledger_.supplied += 1;
        ledger_.supplied_volume += sphere_volume(g.radius);
      } else {
        waiting.push_back(g);
      }
    }
    pending_.swap(waiting);
    if (!pending_.empty()) retry_at_ = s.step_count() + s_.retry_steps;
  }

  /// Grains lost and not yet re-inserted.
  std::size_t pending() const { return pending_.size(); }
  /// The ledger with in_domain from the system now (in_domain counts pending grains as eroded).
  template <class S>
  GrainLedger ledger(const S& s) const {
    GrainLedger l = ledger_;
    l.in_domain = s.particles().size();
    l.domain_volume = 0.0;
    for (double r : s.particles().radius) l.domain_volume += sphere_volume(r);
    return l;
  }

private:
  struct Lost {
    double radius, density;
  };
  SupplySettings<Dim> s_;
  bool started_ = false;
  std::size_t log_seen_ = 0;
  std::size_t halton_ = 1;  // next Halton index (persists: successive grains try new points)
  std::size_t retry_at_ = 0;  // no insertion before this step (after a grain found no room)
  double first_lost_ = 0.0;   // when the oldest pending grain was lost (interval mode)
  std::vector<Lost> pending_;
  GrainLedger ledger_;

  /// The grains (and, in a wedge, their images across its sides) whose centre lies within two
  /// largest radii of the insertion box, binned on cells of that size: a candidate inside the box
  /// can overlap no other grain, so checking the 3^Dim cells around it is exact.
  struct Obstacles {
    Vec<Dim> lo;
    double cell = 0.0;
    std::array<int, Dim> n{};
    std::vector<std::vector<std::pair<Vec<Dim>, double>>> bins;

    template <class S>
    Obstacles(const S& s, const SupplySettings<Dim>& set, const std::vector<Lost>& pending) {
      const auto& p = s.particles();
      double rmax = 0.0;
      for (double r : p.radius) rmax = std::max(rmax, r);
      for (const auto& g : pending) rmax = std::max(rmax, g.radius);
      cell = std::max(2.0 * rmax, 1e-12);
      lo = set.lo - Vec<Dim>::Constant(cell);
      std::size_t total = 1;
      for (int a = 0; a < Dim; ++a) {
        n[a] = std::max(1, static_cast<int>(std::ceil((set.hi[a] - set.lo[a]) / cell)) + 2);
        total *= static_cast<std::size_t>(n[a]);
      }
      bins.resize(total);
      for (std::size_t j = 0; j < p.size(); ++j) {
        add(p.position[j], p.radius[j]);
        if constexpr (Dim == 3) {
          const Wedge& wg = s.domain().wedge;
          if (wg.active())
            for (int sh : {-1, 1}) add(wg.rotate_point(p.position[j], sh), p.radius[j]);
        }
      }
    }
    /// Cell index of x along axis a; -1 or n[a] outside.
    int index(const Vec<Dim>& x, int a) const { return static_cast<int>(std::floor((x[a] - lo[a]) / cell)); }
    void add(const Vec<Dim>& x, double r) {
      std::size_t b = 0, stride = 1;
      for (int a = 0; a < Dim; ++a) {
        const int i = index(x, a);
        if (i < 0 || i >= n[a]) return;  // too far from the box to touch a candidate
        b += static_cast<std::size_t>(i) * stride;
        stride *= static_cast<std::size_t>(n[a]);
      }
      bins[b].emplace_back(x, r);
    }
    /// True when a grain of radius r at x overlaps a binned grain by more than tol.
    bool overlaps(const Vec<Dim>& x, double r, double tol) const {
      std::array<int, Dim> c{};
      for (int a = 0; a < Dim; ++a) c[a] = index(x, a);
      std::array<int, Dim> o{};
      o.fill(-1);
      while (true) {
        std::size_t b = 0, stride = 1;
        bool inside = true;
        for (int a = 0; a < Dim && inside; ++a) {
          const int i = c[a] + o[a];
          inside = i >= 0 && i < n[a];
          b += static_cast<std::size_t>(std::max(i, 0)) * stride;
          stride *= static_cast<std::size_t>(n[a]);
        }
        if (inside)
          for (const auto& [y, ry] : bins[b]) {
            const double rs = r + ry - tol;
            if ((y - x).squaredNorm() < rs * rs) return true;
          }
        int a = 0;  // next offset in {-1, 0, 1}^Dim
        while (a < Dim && ++o[a] > 1) o[a++] = -1;
        if (a == Dim) return false;
      }
    }
  };

  static double halton(std::size_t i, unsigned base) {
    double f = 1.0, r = 0.0;
    while (i > 0) {
      f /= base;
      r += f * static_cast<double>(i % base);
      i /= base;
    }
    return r;
  }

  template <class S>
  bool find_spot(const S& s, const Obstacles& near, double r, Vec<Dim>& out) {
    const auto& walls = static_cast<const S&>(s).walls();
    const double tol = s_.max_overlap * r;
    static constexpr unsigned bases[3] = {2, 3, 5};
    for (int t = 0; t < s_.attempts; ++t) {
      const std::size_t k = halton_++;
      Vec<Dim> x;
      for (int a = 0; a < Dim; ++a) {
        const double lo = s_.lo[a] + r, hi = s_.hi[a] - r;
        const double u = halton(k, bases[a]);
        x[a] = hi > lo ? lo + u * (hi - lo) : 0.5 * (s_.lo[a] + s_.hi[a]);
      }
      bool ok = !near.overlaps(x, r, tol);
      for (std::size_t w = 0; w < walls.size() && ok; ++w) {
        Vec<Dim> nrm;
        if (walls[w].gap(x, nrm) < r - tol) ok = false;
      }
      if (ok) {
        out = x;
        return true;
      }
    }
    return false;
  }
};

}  // namespace sinkhole::dem
