#pragma once
// ThreadShares: the threads' shares of one parallel phase of System's step, moved toward equal
// measured time -- LAMMPS's `fix balance ... weight time`, here between the OpenMP threads of one
// process. A core the host slows (another guest on its hardware) or a share of unequal cost
// would otherwise keep the other thread waiting at the phase's barrier (dem/step_timing.hpp
// shows it as imbalance). Which thread handles which grain never changes the arithmetic
// (System's colour order fixes every grain's sums), so the shares change the speed only.
//
// The shares are cut points 0 = c_0 <= c_1 <= ... <= c_T = 1 on the phase's cost coordinate
// (grain index for the drift and the slabs, wall-weighted cost for the closing kick). After a
// window of steps, each thread's time per unit share gives the shares that would have taken
// equal time (with what each thread did before the phase, where no barrier lies between); the
// cuts move half way there, not at all while the times are within 1% of their mean, and a share
// keeps at least a quarter of the equal one.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace sinkhole::dem {

struct ThreadShares {
  static constexpr double dead_band = 0.01;      // no move while max time / mean time < 1.01
  static constexpr double step_fraction = 0.5;   // move this part of the way to equal times
  static constexpr double min_share = 0.25;      // of the equal share 1/T

  std::vector<double> cut;  // T + 1 cut points

  std::size_t threads() const { return cut.empty() ? 0 : cut.size() - 1; }
  /// Equal shares for T threads.
  void reset(std::size_t T) {
    cut.resize(T + 1);
    for (std::size_t k = 0; k <= T; ++k) cut[k] = static_cast<double>(k) / static_cast<double>(T);
  }
  /// The first of n items in thread k's share (k = T gives n).
  std::size_t start(std::size_t k, std::size_t n) const {
    if (k >= threads()) return n;
    return std::min(n, static_cast<std::size_t>(cut[k] * static_cast<double>(n)));
  }
  /// Moves the cuts from each thread's time in the phase over the window (s) and, where the
  /// work is handed out in pieces (slabs), the share each thread actually had (else the cuts').
  /// With `offset`, each thread's other work before the phase with no barrier between (s): the
  /// shares then equalize offset + phase time (the closing kick making up for the slabs).
  /// Returns whether the cuts moved.
  bool rebalance(const std::vector<double>& seconds, const std::vector<double>* actual = nullptr,
                 const std::vector<double>* offset = nullptr) {
    const std::size_t T = threads();
    if (T < 2 || seconds.size() < T) return false;
    const auto off = [&](std::size_t t) { return offset ? (*offset)[t] : 0.0; };
    double mean = 0.0, worst = 0.0;
    for (std::size_t t = 0; t < T; ++t) {
      if (!(seconds[t] > 0.0)) return false;  // a phase this step does not have
      mean += (seconds[t] + off(t)) / static_cast<double>(T);
      worst = std::max(worst, seconds[t] + off(t));
    }
    if (worst < (1.0 + dead_band) * mean) return false;
    // thread t's time per unit share c_t; equal totals X = off_t + w_t c_t with sum w_t = 1
    std::vector<double> cost(T);
    double inv = 0.0, lead = 0.0;
    for (std::size_t t = 0; t < T; ++t) {
      const double share = actual ? (*actual)[t] : cut[t + 1] - cut[t];
      cost[t] = seconds[t] / std::max(share, 1e-12);
      inv += 1.0 / cost[t];
      lead += off(t) / cost[t];
    }
    const double X = (1.0 + lead) / inv;
    std::vector<double> width(T);
    for (std::size_t t = 0; t < T; ++t) width[t] = std::max(0.0, (X - off(t)) / cost[t]);
    keep_floor(width);
    for (std::size_t t = 0; t < T; ++t) width[t] += (1.0 - step_fraction) * (cut[t + 1] - cut[t] - width[t]);
    keep_floor(width);
    for (std::size_t t = 0; t < T; ++t) cut[t + 1] = cut[t] + width[t];
    cut[T] = 1.0;
    return true;
  }

private:
  // Widths summing to 1 with none below min_share / T: the narrow ones raised, the others scaled.
  static void keep_floor(std::vector<double>& width) {
    const double floor = min_share / static_cast<double>(width.size());
    std::vector<bool> raised(width.size(), false);
    for (std::size_t pass = 0; pass < width.size(); ++pass) {
      double fixed = 0.0, free = 0.0;
      for (std::size_t t = 0; t < width.size(); ++t) {
        if (width[t] <= floor) {
          raised[t] = true;
          width[t] = floor;
        }
        (raised[t] ? fixed : free) += width[t];
      }
      if (free <= 0.0) return;
      const double scale = (1.0 - fixed) / free;
      bool ok = true;
      for (std::size_t t = 0; t < width.size(); ++t)
        if (!raised[t]) ok &= (width[t] *= scale) > floor;
      if (ok) return;
    }
  }
};

}  // namespace sinkhole::dem
