#pragma once
// StepTiming: where a DEM step's wall time goes, per thread -- the breakdown LAMMPS prints at
// the end of a run (Pair, Neigh, Modify, ... with min / avg / max over its ranks), here over the
// OpenMP threads of System's contact region, so a run on two threads shows whether what it
// loses against one is work or waiting (a share of unequal cost, or a core the host slows).
// System records it with SystemSettings::time_phases (off by default): a clock read at each
// phase end, about a dozen a thread and step (a few tenths of a microsecond).
//
// Phases of the contact region, per thread (the one-region Verlet step, System::forces_and_kick;
// other steps have no drift phase there and run their drift and kick as separate loops, counted
// in `other`):
//   drift         Verlet's first half kick and the drift of the thread's grain share (or the
//                 clearing of its forces)
//   pairs         the grain-pair rows of the thread's slabs
//   colour wait   waiting for a neighbouring slab of a lower colour, held by another thread
//   barrier wait  waiting at the barriers inside the region
//   walls + kick  wall rows, effects' forces, local damping and the closing kick
//   fork/join     the rest of the region's wall time, from the master's clock: starting the
//                 threads and waiting at the region's end
// and of the step, by the master: neighbour-list rebuilds, and `other`, what the step spends
// outside the region and the rebuilds (faults, erosion, effects' hooks, non-fused loops).
#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace sinkhole::dem {

enum StepPhase : int {
  phase_drift,
  phase_pairs,
  phase_colour_wait,
  phase_barrier_wait,
  phase_walls_kick,
  phase_fork_join,
  phase_count
};
inline constexpr std::array<const char*, phase_count> step_phase_names = {
    "drift", "pairs", "colour wait", "barrier wait", "walls + kick", "fork/join"};
inline constexpr bool step_phase_is_work(int p) {
  return p == phase_drift || p == phase_pairs || p == phase_walls_kick;
}

/// One thread's phase times, summed over steps (s); a cache line of its own.
struct alignas(64) ThreadPhaseTimes {
  std::array<double, phase_count> seconds{};
  double in_region = 0.0;  // the thread's clock from entering the current region to its last lap
};

struct StepTiming {
  std::vector<ThreadPhaseTimes> threads;  // index: OpenMP thread number in the contact region
  double region_seconds = 0.0;            // wall time of the contact regions (master)
  double neighbour_seconds = 0.0;         // neighbour-list rebuilds inside System::step
  double step_seconds = 0.0;              // wall time inside System::step
  std::size_t steps = 0;

  static double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
  /// Work (drift, pairs, walls + kick) of thread t (s).
  double busy(std::size_t t) const {
    double b = 0.0;
    for (int p = 0; p < phase_count; ++p)
      if (step_phase_is_work(p)) b += threads[t].seconds[static_cast<std::size_t>(p)];
    return b;
  }
  /// The largest thread's work over the mean thread's, minus 1 (0: balanced).
  double imbalance() const {
    if (threads.empty()) return 0.0;
    double mx = 0.0, sum = 0.0;
    for (std::size_t t = 0; t < threads.size(); ++t) {
      mx = std::max(mx, busy(t));
      sum += busy(t);
    }
    return sum > 0.0 ? mx * static_cast<double>(threads.size()) / sum - 1.0 : 0.0;
  }
  /// The share of the threads' region time spent waiting (colour, barrier, fork/join).
  double wait_share() const {
    double wait = 0.0, all = 0.0;
    for (std::size_t t = 0; t < threads.size(); ++t)
      for (int p = 0; p < phase_count; ++p) {
        all += threads[t].seconds[static_cast<std::size_t>(p)];
        if (!step_phase_is_work(p)) wait += threads[t].seconds[static_cast<std::size_t>(p)];
      }
    return all > 0.0 ? wait / all : 0.0;
  }
  /// Adds another record (a run whose System was rebuilt at its sync points).
  StepTiming& operator+=(const StepTiming& o) {
    if (threads.size() < o.threads.size()) threads.resize(o.threads.size());
    for (std::size_t t = 0; t < o.threads.size(); ++t)
      for (int p = 0; p < phase_count; ++p)
        threads[t].seconds[static_cast<std::size_t>(p)] += o.threads[t].seconds[static_cast<std::size_t>(p)];
    region_seconds += o.region_seconds;
    neighbour_seconds += o.neighbour_seconds;
    step_seconds += o.step_seconds;
    steps += o.steps;
    return *this;
  }
  /// Step time outside the contact regions and the rebuilds (s).
  double other_seconds() const { return std::max(0.0, step_seconds - region_seconds - neighbour_seconds); }

  /// A table of min / avg / max over the threads per phase and its share of the step time.
  std::string table() const {
    std::string out;
    char line[160];
    const double total = step_seconds > 0.0 ? step_seconds : 1.0;
    std::snprintf(line, sizeof line,
                  "DEM step timing: %zu steps, %.4g s, %zu thread(s); imbalance %.1f%%, waiting %.1f%%\n", steps,
                  step_seconds, threads.size(), 100.0 * imbalance(), 100.0 * wait_share());
    out += line;
    std::snprintf(line, sizeof line, "  %-13s %11s %11s %11s %8s\n", "phase", "min (s)", "avg (s)", "max (s)", "%step");
    out += line;
    const auto thread_row = [&](const char* name, const auto& seconds_of) {  // min / avg / max over the threads
      double mn = 1e300, mx = 0.0, sum = 0.0;
      for (std::size_t t = 0; t < threads.size(); ++t) {
        const double s = seconds_of(t);
        mn = std::min(mn, s);
        mx = std::max(mx, s);
        sum += s;
      }
      const double avg = sum / static_cast<double>(threads.size());
      std::snprintf(line, sizeof line, "  %-13s %11.4g %11.4g %11.4g %7.1f%%\n", name, mn, avg, mx,
                    100.0 * avg / total);
      out += line;
    };
    if (!threads.empty()) {
      for (int p = 0; p < phase_count; ++p)
        thread_row(step_phase_names[static_cast<std::size_t>(p)],
                   [&](std::size_t t) { return threads[t].seconds[static_cast<std::size_t>(p)]; });
      thread_row("(work)", [&](std::size_t t) { return busy(t); });  // the work phases together: the threads' loads
    }
    const auto master_row = [&](const char* name, double s) {
      std::snprintf(line, sizeof line, "  %-13s %35.4g %7.1f%%\n", name, s, 100.0 * s / total);
      out += line;
    };
    master_row("neighbour", neighbour_seconds);
    master_row("other", other_seconds());
    return out;
  }
};

/// A thread's lap clock in a region: the target, cleared, receives the region's phase times;
/// lap(p) books the time since the previous lap to phase p. With a null target it reads no clock.
class PhaseClock {
public:
  explicit PhaseClock(ThreadPhaseTimes* target) : t_(target) {
    if (!t_) return;
    *t_ = ThreadPhaseTimes{};
    start_ = last_ = StepTiming::now();
  }
  void lap(StepPhase p) {
    if (!t_) return;
    const double now = StepTiming::now();
    t_->seconds[static_cast<std::size_t>(p)] += now - last_;
    last_ = now;
    t_->in_region = last_ - start_;
  }

private:
  ThreadPhaseTimes* t_;
  double start_ = 0.0, last_ = 0.0;
};

}  // namespace sinkhole::dem
