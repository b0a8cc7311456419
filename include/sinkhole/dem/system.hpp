#pragma once
// System<Dim, Law>: grains + walls + neighbour list + integrator. The contact law is a
// template argument (inlined in the contact loop); external forces come in as effects:
//
//   dem::System<3> sys(dem::table_5_1_law<3>(), dem::table_5_1_law<3>());   // grain, wall law
//   sys.add_grain({0, 0, 0.01}, 0.75e-3, 2650.0);
//   sys.walls().add_box(lo, hi);                     // or sys.add_wall(Wall<3>::pipe(...))
//   sys.set_time_step(sys.auto_time_step());         // 0.2 sqrt(m_min/k_max)
//   dem::Gravity<3> gravity;
//   sys.run(1000, gravity);                          // or sys.step(gravity, drag, ...)
//
// Step (velocity Verlet, the default; Integrator::symplectic_euler is the alternative):
//   v += dt/2 F/m, w += dt/2 T/I; x += dt v           (tunnelling and NaN checks)
//   rebuild the neighbour list if max |x - x_ref| > skin/2
//   effects' pre_force; contact forces (grain pairs, walls); effects' add_force;
//   PFC local damping F_k -= alpha |F_k| sign(v_k) (Table 5.1: alpha = 0.1);
//   v += dt/2 F/m, w += dt/2 T/I; t += dt; erosion; effects' post_step.
// Threads: OpenMP with `threads` (0 = the OpenMP default); any thread count gives bit-identical
// trajectories (see neighbor/cell_list.hpp and the fixed-size blocks below).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#define SINKHOLE_DEM_OMP(x) _Pragma(#x)
#else
#define SINKHOLE_DEM_OMP(x)
#endif

#include "../core/error.hpp"
#include "contact/law.hpp"
#include "contact/linear_batch.hpp"
#include "domain.hpp"
#include "effects.hpp"
#include "energy.hpp"
#include "erosion.hpp"
#include "neighbor/cell_list.hpp"
#include "particles.hpp"
#include "step_timing.hpp"
#include "thread_balance.hpp"
#include "timestep.hpp"
#include "walls/wall_set.hpp"

namespace sinkhole::dem {

enum class Integrator { velocity_verlet, symplectic_euler };

struct SystemSettings {
  double skin = 0.15e-3;                       // Verlet skin (m)
  double local_damping = 0.1;                  // PFC local damping alpha (Table 5.1); 0 = off
  Integrator integrator = Integrator::velocity_verlet;
  bool track_energy = false;                   // fill Energy's elastic and dissipated terms
  double safety = default_time_step_safety;    // for auto_time_step() and the guard's warning
  int threads = 0;                             // OpenMP threads; 0 = omp_get_max_threads()
  bool one_region_step = true;                 // a Verlet step's phases in one parallel region where
                                               // possible (same bits; false: separate phases)
  bool time_phases = false;                    // record where the step's time goes (step_timing())
  bool balance_threads = true;                 // move the threads' shares toward equal measured time
                                               // (thread_balance.hpp; the same bits)
};

template <int Dim, class Law = LinearLaw<Dim>>
class System {
  static_assert(valid_dimension<Dim>, "System<Dim>: Dim must be 2 (disks) or 3 (spheres)");
  static_assert(Law::dim == Dim, "System<Dim, Law>: the contact law is for another dimension");

public:
  using VecD = Vec<Dim>;
  using SpinD = Spin<Dim>;
  using History = typename Law::History;
  using ErosionHandler = std::function<ErosionAction(const ErosionEvent<Dim>&, Particles<Dim>&, std::size_t)>;
  static constexpr int dim = Dim;

  explicit System(const Law& grain_law = Law{}, const Law& wall_law = Law{},
                  const Domain<Dim>& domain = Domain<Dim>{}, const SystemSettings& settings = {})
      : law_(grain_law), wall_law_(wall_law), domain_(domain), settings_(settings) {
    domain_.validate();
    kernel_isa_ = active_kernel_isa();  // a bad SINKHOLE_KERNEL_ISA fails here
    set_settings(settings);
  }

  /// The instruction set of the contact batch kernel and the local damping (kernel_isa.hpp).
  KernelIsa kernel_isa() const { return kernel_isa_; }

  // ---- grains ----
  Particles<Dim>& particles() { return p_; }
  const Particles<Dim>& particles() const { return p_; }
  std::size_t size() const { return p_.size(); }

  /// Adds a grain (radius in m, density in kg/m^3); returns its id.
  GrainId add_grain(const VecD& x, double radius, double density, const VecD& v = VecD::Zero(),
                    GrainTag tag = GrainTag::original) {
    const GrainId id = p_.add(x, radius, density, v, tag);
    structure_changed();
    return id;
  }
  /// Removes the grain at storage index i (swap with the last grain).
  void remove_grain_at(std::size_t i) {
    p_.remove_at(i);
    dirty_ = true;
  }
  /// Call after moving grains or changing radii/masses by hand through particles().
  void structure_changed() {
    dirty_ = true;
    forces_valid_ = false;
    dt_checked_ = false;
  }

  // ---- walls ----
  /// Mutable walls (marks the wall contacts for a rebuild); prefer add_wall().
  WallSet<Dim>& walls() { structure_changed(); return walls_; }
  const WallSet<Dim>& walls() const { return walls_; }
  std::size_t add_wall(const Wall<Dim>& w) {
    structure_changed();
    return walls_.add(w);
  }

  // ---- laws, domain, settings ----
  const Law& law() const { return law_; }
  const Law& wall_law() const { return wall_law_; }
  void set_law(const Law& grain_law) { law_ = grain_law; forces_valid_ = false; dt_checked_ = false; }
  void set_wall_law(const Law& wall_law) { wall_law_ = wall_law; forces_valid_ = false; dt_checked_ = false; }
  const Domain<Dim>& domain() const { return domain_; }
  void set_domain(const Domain<Dim>& d) { d.validate(); domain_ = d; structure_changed(); }
  const SystemSettings& settings() const { return settings_; }
  void set_settings(const SystemSettings& s) {
    require(s.skin > 0.0 && std::isfinite(s.skin), "System: skin must be positive");
    require(s.local_damping >= 0.0 && s.local_damping < 1.0, "System: local damping must be in [0, 1)");
    require(s.safety > 0.0, "System: time-step safety factor must be positive");
    settings_ = s;
#ifdef _OPENMP
    threads_ = s.threads > 0 ? s.threads : omp_get_max_threads();
#else
    threads_ = 1;
#endif
    dirty_ = true;
    dt_checked_ = false;
  }
  int threads() const { return threads_; }

  // ---- time ----
  double time() const { return time_; }
  void set_time(double t) { time_ = t; }
  std::size_t step_count() const { return step_; }
  double time_step() const { return dt_; }
  /// Sets dt; refuses it above the stability limit sqrt(m_min/k_max) (sinkhole::Error) and
  /// warns above the safety factor. Re-checked when grains or laws change.
  void set_time_step(double dt) {
    require(std::isfinite(dt) && dt > 0.0, "System::set_time_step: dt must be positive, got " + std::to_string(dt));
    dt_ = dt;
    dt_checked_ = false;
    if (min_movable_mass() > 0.0) check_dt();
  }
  /// The stability limit sqrt(m_min / k_max) for the current grains and laws.
  double stability_limit() const { return dem::stability_limit(min_movable_mass(), max_stiffness()); }
  /// safety * sqrt(m_min / k_max).
  double auto_time_step(double safety = -1.0) const {
    return (safety > 0.0 ? safety : settings_.safety) * stability_limit();
  }
  double max_stiffness() const { return std::max(law_.stiffness_estimate(), wall_law_.stiffness_estimate()); }
  double min_movable_mass() const {
    double m = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p_.size(); ++i)
      if (p_.inv_mass[i] > 0.0) m = std::min(m, p_.mass[i]);
    return std::isfinite(m) ? m : 0.0;
  }

  // ---- stepping ----
  /// One time step with the given effects (see effects.hpp).
  template <class... Effects>
  void step(Effects&&... effects) {
    const double t_begin = settings_.time_phases ? StepTiming::now() : 0.0;
    if (dt_ <= 0.0) set_time_step(auto_time_step());
    if (!dt_checked_) check_dt();
    if (settings_.integrator == Integrator::velocity_verlet) {
      if (!forces_valid_) {
        rebuild_if_needed(true);
        compute_forces(0.0, effects...);
        finish<false, false>(effects...);  // total force at the start state, no kick
        forces_valid_ = true;
      }
      bool stepped = false;  // the drift, forces and kick in one parallel region (forces_and_kick)
      if (fusable() && !dirty_ && nl_.reference_position.size() == p_.size() && !(pre_force_needed(effects) || ...)) {
        stepped = forces_and_kick<true>(dt_, effects...);
        if (!stepped) {  // the drift asks for a rebuild before the forces
          rebuild_if_needed(false);
          stepped = forces_and_kick<false>(dt_, effects...);
        }
      }
      if (!stepped) {
        kick_drift(true);
        rebuild_if_needed(false);
        if (fusable()) {
          forces_and_kick<false>(dt_, effects...);
        } else {
          compute_forces(dt_, effects...);
          finish<true, false>(effects...);
        }
      }
    } else {
      rebuild_if_needed(false);
      compute_forces(dt_, effects...);
      finish<true, true>(effects...);
      forces_valid_ = true;
    }
    time_ += dt_;
    ++step_;
    if (pending_error_.size()) {
      std::string e;
      e.swap(pending_error_);
      throw Error(e);
    }
    erode();
    (post_step_one(effects), ...);
    if (settings_.time_phases) {
      timing_.step_seconds += StepTiming::now() - t_begin;
      ++timing_.steps;
    }
  }

  template <class... Effects>
  void run(std::size_t steps, Effects&&... effects) {
    for (std::size_t k = 0; k < steps; ++k) step(effects...);
  }

  // ---- erosion ----
  const std::vector<ErosionEvent<Dim>>& erosion_log() const { return erosion_log_; }
  void clear_erosion_log() { erosion_log_.clear(); }
  /// Eroded solid volume so far (m^3).
  double eroded_volume() const {
    double v = 0.0;
    for (const auto& e : erosion_log_) v += e.volume;
    return v;
  }
  /// Called for each grain passing a defect; return keep after moving the grain elsewhere.
  void set_erosion_handler(ErosionHandler h) { erosion_handler_ = std::move(h); }

  // ---- energy ----
  /// Kinetic energy now; elastic terms of the last force evaluation and cumulative
  /// dissipation (the latter two only with settings.track_energy).
  Energy energy() const {
    Energy e = ledger_;
    double kt = 0.0, kr = 0.0;
    for (std::size_t i = 0; i < p_.size(); ++i) {
      if (p_.inv_mass[i] == 0.0) continue;
      kt += 0.5 * p_.mass[i] * p_.velocity[i].squaredNorm();
      kr += 0.5 * p_.inertia[i] * spin_norm2(p_.spin[i]);
    }
    e.kinetic_translational = kt;
    e.kinetic_rotational = kr;
    return e;
  }
  void reset_energy_ledger() { ledger_ = Energy{}; }

  // ---- threads ----
  /// The threads' current shares of the drift, the slabs and the closing kick (balance_threads;
  /// thread_balance.hpp), for diagnostics and tests.
  struct Shares {
    const ThreadShares& drift;
    const ThreadShares& slabs;
    const ThreadShares& tail;
  };
  Shares thread_shares() const { return {drift_shares_, slab_shares_, tail_shares_}; }

  // ---- timing ----
  /// Where the steps' wall time went since the last reset, per thread and phase (with
  /// settings.time_phases; step_timing.hpp).
  const StepTiming& step_timing() const { return timing_; }
  void reset_step_timing() { timing_ = StepTiming{}; }
  /// Switches settings.time_phases alone (set_settings would also ask for a neighbour rebuild).
  void set_time_phases(bool on) { settings_.time_phases = on; }

  // ---- neighbour list ----
  const NeighborList<Dim, History>& neighbor_list() const { return nl_; }
  /// Mutable neighbour list, for restoring contact histories from a checkpoint after rebuild()
  /// (scene/state.hpp); the next build carries them over by grain id.
  NeighborList<Dim, History>& neighbor_list_for_restore() { return nl_; }
  /// Forces a neighbour rebuild at the next step.
  void request_rebuild() { dirty_ = true; }
  /// Rebuilds now (re-sorts the grains).
  void rebuild() {
    nl_.build(p_, domain_, walls_, settings_.skin);
    dirty_ = false;
  }
  /// Grain, neighbour and contact storage per grain (bytes).
  double bytes_per_grain() const {
    if (p_.empty()) return 0.0;
    return static_cast<double>(Particles<Dim>::bytes_per_grain()) +
           static_cast<double>(nl_.bytes()) / static_cast<double>(p_.size());
  }
  /// Number of grain pairs in contact (overlap > 0) at the current positions.
  std::size_t contact_count() const {
    std::size_t c = 0;
    for (std::size_t i = 0; i + 1 < nl_.offset.size() && i < p_.size(); ++i)
      for (std::uint32_t k = nl_.offset[i]; k < nl_.offset[i + 1]; ++k) {
        const std::uint32_t j = nl_.neighbor[k];
        const double rs = p_.radius[i] + p_.radius[j];
        if (nl_.separation(p_.position[i], p_.position[j]).squaredNorm() < rs * rs) ++c;
      }
    if constexpr (Dim == 3)
      for (std::size_t k = 0; k < nl_.cross_i.size(); ++k) {
        const std::uint32_t i = nl_.cross_i[k], j = nl_.cross_j[k];
        const double rs = p_.radius[i] + p_.radius[j];
        if ((p_.position[i] - nl_.wedge.rotate_point(p_.position[j], -1)).squaredNorm() < rs * rs) ++c;
      }
    return c;
  }

private:
  static constexpr std::size_t block = 1024;  // fixed grain blocks: deterministic reductions
  static constexpr std::size_t parallel_threshold = 512;  // fewer grains: run serially

  Particles<Dim> p_;
  Law law_, wall_law_;
  Domain<Dim> domain_;
  SystemSettings settings_;
  WallSet<Dim> walls_;
  std::vector<std::size_t> eroding_;  // erode(): the walls that erode, this step
  NeighborList<Dim, History> nl_;
  int threads_ = 1;
  double dt_ = 0.0;
  double time_ = 0.0;
  std::size_t step_ = 0;
  bool dirty_ = true;
  bool forces_valid_ = false;
  bool dt_checked_ = false;
  double warned_ratio_ = 0.0;  // dt / limit of the last warning: warn once, not at every re-check
  double max_disp2_ = std::numeric_limits<double>::infinity();
  Energy ledger_;
  std::vector<EnergyTally> slab_tally_;
  // per slab: contact_epoch_ once the slab's rows are done (a copy of the System gets fresh flags)
  struct SlabFlags {
    std::vector<std::atomic<std::uint64_t>> flags;
    SlabFlags() = default;
    SlabFlags(const SlabFlags& o) : flags(o.flags.size()) {}
    SlabFlags(SlabFlags&&) noexcept = default;
    SlabFlags& operator=(const SlabFlags& o) {
      flags = std::vector<std::atomic<std::uint64_t>>(o.flags.size());
      return *this;
    }
    SlabFlags& operator=(SlabFlags&&) noexcept = default;
  } slab_done_;
  std::uint64_t contact_epoch_ = 0;
  // per slab: stage the kernel's inputs in the sort this step (pair_rows_batched); set from the
  // slab's share of touching pairs in the previous step
  std::vector<std::uint8_t> slab_stage_in_sort_;
  std::vector<double> block_acc_;  // per block: local dissipation, external work, dashpot loss
  std::vector<double> thread_disp2_;  // per thread: largest squared drift since the rebuild (forces_and_kick)
  KernelIsa kernel_isa_ = KernelIsa::compiled;  // the batch kernel's and the damping's variant (kernel_isa.hpp)
  // viscous parts of the contact force and torque per grain (track_energy): dashpot, and the
  // tangential dashpot while sliding (booked as Coulomb loss)
  std::vector<VecD> dash_f_, slip_f_;
  std::vector<SpinD> dash_t_, slip_t_;
  std::vector<ErosionEvent<Dim>> erosion_log_;
  ErosionHandler erosion_handler_;
  std::string pending_error_;
  StepTiming timing_;
  // per thread: this contact region's phase times (with time_phases or balance_threads)
  std::vector<ThreadPhaseTimes> lap_;
  // the threads' shares of the drift, the slabs and the closing kick (balance_threads), and the
  // phase times they are rebalanced from, summed over balance_window regions
  ThreadShares drift_shares_, slab_shares_, tail_shares_;
  std::vector<ThreadPhaseTimes> balance_sum_;
  std::size_t balance_regions_ = 0;
  static constexpr std::size_t balance_window = 16;

  std::size_t blocks() const { return (p_.size() + block - 1) / block; }
  // The grain range of one iteration of a per-grain parallel loop: the fixed blocks when the loop
  // sums energies (deterministic reductions), else one equal share per thread -- the shares of
  // kick_drift's static schedule and, until balance_threads moves them, of the contact slabs'
  // owners, so each phase of a step finds a grain's data in the cache of the core that last
  // wrote it.
  std::size_t loop_block(bool sums) const {
    const std::size_t n = p_.size(), T = static_cast<std::size_t>(std::max(threads_, 1));
    return sums || T == 1 || n == 0 ? block : (n + T - 1) / T;
  }
  // Half the period along each periodic axis, infinite along the others.
  VecD half_periods() const {
    VecD h;
    for (int a = 0; a < Dim; ++a)
      h[a] = nl_.period[a] > 0.0 ? 0.5 * nl_.period[a] : std::numeric_limits<double>::infinity();
    return h;
  }
  // The minimum image of a separation (pairs are listed within half a period).
  static SINKHOLE_DEM_INLINE void minimum_image(VecD& d, const VecD& period, const VecD& half) {
    for (int a = 0; a < Dim; ++a) {  // branches: selects here made the scalar pair loop 1.3x slower
      if (d[a] > half[a]) d[a] -= period[a];
      else if (d[a] < -half[a]) d[a] += period[a];
    }
  }
  static SINKHOLE_DEM_INLINE double sign_of(double x) { return static_cast<double>((x > 0.0) - (x < 0.0)); }
  // PFC's local damping on n force (or torque) components: x += -alpha |x| sign(y); a flat loop
  // that vectorizes, SSE2 builds' with AVX-512 too (damp_components(isa, ...), kernel_isa.hpp).
  static SINKHOLE_DEM_INLINE void damp_components_body(double* __restrict x, const double* __restrict y, std::size_t n,
                                                       double alpha) {
    for (std::size_t k = 0; k < n; ++k) x[k] += -alpha * std::abs(x[k]) * sign_of(y[k]);
  }
  SINKHOLE_DEM_ISA_VARIANTS_OF(damp_components, damp_components_body, )
  static constexpr std::size_t finish_chunk = 256;  // grains per pass of finish's effects and damping

  void check_dt() {
    const double m = min_movable_mass();
    if (m > 0.0) {
      const double ratio = dt_ / dem::stability_limit(m, max_stiffness());
      if (check_time_step(dt_, m, max_stiffness(), settings_.safety, ratio > warned_ratio_ * (1 + 1e-9)) ==
          TimeStepCheck::above_safety)
        warned_ratio_ = std::max(warned_ratio_, ratio);
    }
    dt_checked_ = true;
  }

  void rebuild_if_needed(bool force) {
    const double h = 0.5 * settings_.skin;
    if (force || dirty_ || nl_.reference_position.size() != p_.size() || max_disp2_ > h * h) {
      const double t0 = settings_.time_phases ? StepTiming::now() : 0.0;
      nl_.build(p_, domain_, walls_, settings_.skin);
      if (settings_.time_phases) timing_.neighbour_seconds += StepTiming::now() - t0;
      dirty_ = false;
      max_disp2_ = 0.0;
    }
  }

  // Non-finite / tunnelling reports: the lowest grain index wins (deterministic).
  struct Fault {
    std::size_t index = std::numeric_limits<std::size_t>::max();
    int what = 0;  // 1 velocity, 2 position, 3 force, 4 torque, 5 spin, 6 tunnelling
  };

  [[noreturn]] void throw_fault(const Fault& f, bool before_step) {
    std::ostringstream os;
    const std::size_t i = f.index;
    const std::size_t stepno = before_step ? step_ : step_ + 1;
    static const char* names[] = {"", "velocity", "position", "force", "torque", "spin"};
    if (f.what == 6) {
      os << "grain id " << p_.id[i] << " moved more than the neighbour skin " << settings_.skin
         << " m in one step at step " << stepno << " (t = " << time_ << " s): speed "
         << p_.velocity[i].norm() << " m/s, time step " << dt_ << " s, displacement "
         << p_.velocity[i].norm() * dt_ << " m; reduce the time step or increase the skin";
    } else {
      os << "non-finite " << names[f.what] << " of grain id " << p_.id[i] << " (storage index " << i
         << ") at step " << stepno << " (t = " << time_ << " s)";
    }
    throw Error(os.str());
  }

  // First half kick and drift (velocity Verlet).
  void kick_drift(bool verlet) {
    (void)verlet;
    const std::size_t n = p_.size();
    double md2 = 0.0;
    std::size_t bad = std::numeric_limits<std::size_t>::max();
    const std::ptrdiff_t nn = static_cast<std::ptrdiff_t>(n);
    const bool par = threads_ > 1 && n > parallel_threshold;
    const std::ptrdiff_t share = par ? (nn + threads_ - 1) / threads_ : std::max<std::ptrdiff_t>(nn, 1);
    SINKHOLE_DEM_OMP(omp parallel for num_threads(threads_) if(par) schedule(static) reduction(max: md2) reduction(min: bad))
    for (std::ptrdiff_t lo = 0; lo < nn; lo += share)  // one share per thread, as forces_and_kick's
      kick_drift_range<false>(static_cast<std::size_t>(lo), static_cast<std::size_t>(std::min(nn, lo + share)), md2, bad);
    max_disp2_ = md2;
    kick_drift_fault(bad);
  }

  // Verlet's first half kick and the drift on grains [lo, hi) (with ZeroForces, the forces and
  // torques are cleared after their last use); md2 and bad are maxed / minned in.
  template <bool ZeroForces>
  void kick_drift_range(std::size_t lo, std::size_t hi, double& md2, std::size_t& bad) {
    const double h = 0.5 * dt_;
    const double dt = dt_;
    const double skin2 = settings_.skin * settings_.skin;
    auto* __restrict x = p_.position.data();
    auto* __restrict v = p_.velocity.data();
    auto* __restrict w = p_.spin.data();
    auto* __restrict f = p_.force.data();
    auto* __restrict t = p_.torque.data();
    const double* __restrict im = p_.inv_mass.data();
    const double* __restrict ii = p_.inv_inertia.data();
    const auto* xr = nl_.reference_position.size() >= p_.size() ? nl_.reference_position.data() : nullptr;
    for (std::size_t i = lo; i < hi; ++i) {
      v[i] += (h * im[i]) * f[i];
      w[i] += (h * ii[i]) * t[i];
      if constexpr (ZeroForces) {
        f[i].setZero();
        t[i] = zero_spin<Dim>();
      }
      const VecD dx = dt * v[i];
      x[i] += dx;
      const double dx2 = dx.squaredNorm();
      if (xr) md2 = std::max(md2, (x[i] - xr[i]).squaredNorm());
      if (!(dx2 <= skin2 && finite_probe(x[i]) + finite_probe(w[i]) == 0.0)) bad = std::min(bad, i);
    }
  }

  void kick_drift_fault(std::size_t bad) {
    if (bad == std::numeric_limits<std::size_t>::max()) return;
    Fault fl{bad, 0};
    if (!p_.velocity[bad].allFinite()) fl.what = 1;
    else if (!p_.position[bad].allFinite()) fl.what = 2;
    else if (!spin_finite(p_.spin[bad])) fl.what = 5;
    else fl.what = 6;
    throw_fault(fl, false);
  }

  template <class... Effects>
  void compute_forces(double dt_hist, Effects&... effects) {
    (pre_force_one(effects), ...);
    const std::size_t n = p_.size();
    auto* f = p_.force.data();
    auto* t = p_.torque.data();
    const std::ptrdiff_t nn = static_cast<std::ptrdiff_t>(n);
    SINKHOLE_DEM_OMP(omp parallel for num_threads(threads_) if(threads_ > 1 && n > parallel_threshold) schedule(static))
    for (std::ptrdiff_t i = 0; i < nn; ++i) {
      f[i].setZero();
      t[i] = zero_spin<Dim>();
    }
    if (settings_.track_energy) {
      dash_f_.assign(n, VecD::Zero());
      dash_t_.assign(n, zero_spin<Dim>());
      slip_f_.assign(n, VecD::Zero());
      slip_t_.assign(n, zero_spin<Dim>());
      if (nl_.periodic) contacts<true, true>(dt_hist);
      else contacts<true, false>(dt_hist);
    } else {
      if (nl_.periodic) contacts<false, true>(dt_hist);
      else contacts<false, false>(dt_hist);
    }
    if constexpr (Dim == 3) {
      if (!nl_.cross_i.empty()) {
        if (settings_.track_energy) wedge_contacts<true>(dt_hist);
        else wedge_contacts<false>(dt_hist);
      }
    }
  }

  SINKHOLE_DEM_INLINE bool pair_kinematics(ContactKinematics<Dim>& k, const VecD& d, double d2, double ri, double rj,
                                           double imi, double imj, const VecD& vi, const VecD& vj, const SpinD& wi,
                                           const SpinD& wj) const {
    return grain_pair_kinematics<Law::uses_effective_radius, Law::has_rolling>(k, d, d2, ri, rj, imi, imj, vi, vj, wi, wj);
  }

  // Pairs across a wedge's rotationally periodic sides (serial, after the coloured loop): grain
  // i with the image of j turned by -angle (position, velocity and spin turned alike); j gets
  // the reaction turned back by +angle. A grain with its own image (near the axis) gets both.
  template <bool Track>
  void wedge_contacts(double dt) {
    const Wedge& wg = nl_.wedge;
    EnergyTally tally;
    ContactKinematics<Dim> k{};
    for (std::size_t q = 0; q < nl_.cross_i.size(); ++q) {
      const std::uint32_t i = nl_.cross_i[q], j = nl_.cross_j[q];
      History& h = nl_.cross_history[q];
      const VecD d = p_.position[i] - wg.rotate_point(p_.position[j], -1);
      const double rs = p_.radius[i] + p_.radius[j];
      const double d2 = d.squaredNorm();
      if (d2 >= rs * rs) {
        if constexpr (Track) tally.dissipated_friction += law_.released_energy(h);
        h = History{};
        continue;
      }
      if (!pair_kinematics(k, d, d2, p_.radius[i], p_.radius[j], p_.inv_mass[i], p_.inv_mass[j], p_.velocity[i],
                           wg.rotate_vector(p_.velocity[j], -1), p_.spin[i], wg.rotate_vector(p_.spin[j], -1)))
        continue;
      VecD fij;
      SpinD tii, tjj;
      ContactDashpot<Dim> dash;
      law_.template evaluate<Track>(k, h, dt, tally, fij, tii, tjj, dash);
      p_.force[i] += fij;
      p_.force[j] -= wg.rotate_vector(fij, 1);
      p_.torque[i] += tii;
      p_.torque[j] += wg.rotate_vector(tjj, 1);
      if constexpr (Track) {
        dash_f_[i] += dash.force_i;
        dash_f_[j] -= wg.rotate_vector(dash.force_i, 1);
        dash_t_[i] += dash.torque_i;
        dash_t_[j] += wg.rotate_vector(dash.torque_j, 1);
        slip_f_[i] += dash.slip_force_i;
        slip_f_[j] -= wg.rotate_vector(dash.slip_force_i, 1);
        slip_t_[i] += dash.slip_torque_i;
        slip_t_[j] += wg.rotate_vector(dash.slip_torque_j, 1);
      }
    }
    if constexpr (Track) {
      ledger_.elastic_normal += tally.elastic_normal;
      ledger_.elastic_tangential += tally.elastic_tangential;
      ledger_.elastic_rolling += tally.elastic_rolling;
      ledger_.dissipated_viscous += tally.dissipated_viscous;
      ledger_.dissipated_friction += tally.dissipated_friction;
    }
  }

  // Whether a Verlet step may run its contacts and its closing kick in one parallel region
  // (forces_and_kick): no energy sums (their blocks are fixed, not per thread) and no serial
  // pairs across a wedge's sides after the coloured loop.
  bool fusable() const { return settings_.one_region_step && !settings_.track_energy && nl_.cross_i.empty(); }

  // A Verlet step's phases after the drift in one parallel region: each thread zeroes the
  // forces of its grain share (with KickDrift: first kicks and drifts it, kick_drift), runs its
  // slabs, then its share of the wall rows and closing kick (finish<true, false>; a wall row and
  // the kick touch only their own grain, so each piece of the share waits only for the slabs
  // whose rows touch its grains, when_grains_complete, not for a barrier; the share is one of
  // equal cost, wall_share_start, as the floor's grains have the wall rows): per step three
  // fork/joins and two barriers fewer than the separate phases, with
  // the same operations per grain in the same order (the same bits). With KickDrift, false when
  // the drift calls for a neighbour rebuild before the forces (then not computed).
  template <bool KickDrift, class... Effects>
  bool forces_and_kick(double dt_hist, Effects&... effects) {
    if constexpr (!KickDrift) (pre_force_one(effects), ...);  // with KickDrift, none is needed
    const std::size_t none = std::numeric_limits<std::size_t>::max();
    const double half_skin2 = 0.25 * settings_.skin * settings_.skin;
    std::atomic<std::size_t> bad{none}, drift_bad{none};
    const auto lower = [](std::atomic<std::size_t>& to, std::size_t v) {
      for (std::size_t b = to.load(); v < b && !to.compare_exchange_weak(b, v);) {
      }
    };
    thread_disp2_.assign(static_cast<std::size_t>(std::max(threads_, 1)), 0.0);
    const auto head = [&](std::size_t lo, std::size_t hi, std::size_t me) {
      if constexpr (KickDrift) {
        std::size_t b = none;
        double md2 = 0.0;  // a local: thread_disp2_'s entries share a cache line
        kick_drift_range<true>(lo, hi, md2, b);
        thread_disp2_[me] = md2;
        lower(drift_bad, b);
      } else {
        for (std::size_t i = lo; i < hi; ++i) {
          p_.force[i].setZero();
          p_.torque[i] = zero_spin<Dim>();
        }
      }
    };
    const auto proceed = [&]() {  // every thread decides alike, from what all wrote before the barrier
      if constexpr (!KickDrift) return true;
      double md2 = 0.0;
      for (const double d : thread_disp2_) md2 = std::max(md2, d);
      return drift_bad.load() == none && md2 <= half_skin2;
    };
    const auto tail = [&](std::size_t lo, std::size_t hi) {
      EnergyTally dummy;
      if (!walls_.empty()) wall_rows<false>(lo, hi, dt_hist, dummy);
      double md2 = 0.0;
      std::size_t my_bad = none;
      finish_range<true, false>(lo, hi, false, nullptr, md2, my_bad, effects...);
      lower(bad, my_bad);
    };
    const FusedPhases<decltype(head), decltype(proceed), decltype(tail)> phases{head, proceed, tail};
    if (nl_.periodic) contacts<false, true>(dt_hist, &phases);
    else contacts<false, false>(dt_hist, &phases);
    if constexpr (KickDrift) {
      max_disp2_ = 0.0;
      for (const double d : thread_disp2_) max_disp2_ = std::max(max_disp2_, d);
      kick_drift_fault(drift_bad.load());
      if (!phases.proceed()) return false;
    }
    record_fault(bad.load());
    return true;
  }
  // The per-thread phases around the slabs (forces_and_kick), each on the thread's grain share:
  // head(lo, hi, thread) before the slabs, proceed() after head's barrier, tail(lo, hi) after
  // the slabs.
  template <class Head, class Proceed, class Tail>
  struct FusedPhases {
    Head head;
    Proceed proceed;
    Tail tail;
  };

  // With `phases`, each thread runs phases->head on its grain share first, then (if
  // phases->proceed()) its slabs and phases->tail instead of the wall rows.
  template <bool Track, bool Periodic, class Phases = std::nullptr_t>
  void contacts(double dt, const Phases* phases = nullptr) {
    constexpr bool fused = !std::is_same_v<Phases, std::nullptr_t>;
    const std::size_t slabs = nl_.slab_start.size() - 1;
    if constexpr (Track) slab_tally_.assign(slabs, EnergyTally{});
    const std::size_t n = p_.size();
    const std::size_t bs = loop_block(Track), nb = (n + bs - 1) / bs;
    std::vector<EnergyTally> wall_tally;
    if constexpr (Track) wall_tally.assign(nb, EnergyTally{});
    const bool par = threads_ > 1 && n > parallel_threshold;
    const std::size_t team = par ? static_cast<std::size_t>(threads_) : 1;
    const bool timed = settings_.time_phases, balancing = settings_.balance_threads && par;
    if (balancing && slab_shares_.threads() != team) {
      for (ThreadShares* sh : {&drift_shares_, &slab_shares_, &tail_shares_}) sh->reset(team);
      balance_sum_.assign(team, ThreadPhaseTimes{});
      balance_regions_ = 0;
    }
    // A slab belongs to the thread whose share of the grain index range holds its middle grain:
    // contiguous shares as the per-grain loops' (equal, or with balance_threads the balanced
    // ones of slab_shares_), so a grain's force is summed, kicked and drifted on one core (no
    // cache lines moving between cores from phase to phase; a dynamic schedule made two threads
    // 1.1x on guo-run4).
    const auto owner = [&](std::size_t s, std::size_t T) -> std::size_t {
      const std::size_t mid = (static_cast<std::size_t>(nl_.slab_start[s]) + nl_.slab_start[s + 1]) / 2;
      if (balancing && T == slab_shares_.threads()) {
        std::size_t k = 0;
        while (k + 1 < T && mid >= slab_shares_.start(k + 1, n)) ++k;
        return k;
      }
      return n ? std::min(T - 1, mid * T / n) : 0;
    };
    if (slab_done_.flags.size() != slabs) slab_done_.flags = std::vector<std::atomic<std::uint64_t>>(slabs);
    if (slab_stage_in_sort_.size() != slabs) slab_stage_in_sort_.assign(slabs, 0);
    const std::uint64_t epoch = ++contact_epoch_;
    const bool clocked = timed || balancing;
    if (clocked && lap_.size() < team) lap_.resize(team);
    const double region_begin = clocked ? StepTiming::now() : 0.0;
    SINKHOLE_DEM_OMP(omp parallel num_threads(threads_) if(par))
    {
#ifdef _OPENMP
      const std::size_t T = static_cast<std::size_t>(omp_get_num_threads()), me = static_cast<std::size_t>(omp_get_thread_num());
#else
      const std::size_t T = 1, me = 0;
#endif
      const bool cut = balancing && T == drift_shares_.threads();  // else equal shares
      const std::size_t share = (n + T - 1) / T;
      const std::size_t lo = cut ? drift_shares_.start(me, n) : std::min(n, me * share);
      const std::size_t hi = cut ? drift_shares_.start(me + 1, n) : std::min(n, lo + share);
      PhaseClock clock(clocked && me < lap_.size() ? &lap_[me] : nullptr);
      bool proceed = true;
      if constexpr (fused) {
        phases->head(lo, hi, me);
        clock.lap(phase_drift);
        SINKHOLE_DEM_OMP(omp barrier)
        clock.lap(phase_barrier_wait);
        proceed = phases->proceed();
      }
      if (proceed) {
        for (const std::size_t s : slab_schedule(T, me, owner)) {
          wait_for_lower_colours(s, epoch, clock);
          EnergyTally dummy;
          EnergyTally& tally = Track ? slab_tally_[s] : dummy;
          if constexpr (!Track && batchable_law<Law>) {
            const std::size_t lo_s = nl_.slab_start[s], hi_s = nl_.slab_start[s + 1];
            const double touching = slab_stage_in_sort_[s] ? pair_rows_batched<Periodic, true>(lo_s, hi_s, dt)
                                                           : pair_rows_batched<Periodic, false>(lo_s, hi_s, dt);
            // written only on a change: the flags of all slabs share a cache line, and a store
            // every step would move it between the cores
            const std::uint8_t stage = touching >= stage_in_sort_above;
            if (slab_stage_in_sort_[s] != stage) slab_stage_in_sort_[s] = stage;
          } else
            pair_rows<Track, Periodic>(nl_.slab_start[s], nl_.slab_start[s + 1], dt, tally);
          slab_done_.flags[s].store(epoch, std::memory_order_release);
        }
        clock.lap(phase_pairs);
        if constexpr (fused) {  // no barrier: each piece of the share once its grains' rows are done
          const auto at = [&](std::size_t k) { return cut ? tail_shares_.cut[k] : static_cast<double>(k) / T; };
          when_grains_complete(wall_share_start(at(me), tail_per_grain), wall_share_start(at(me + 1), tail_per_grain),
                               epoch, clock, [&](std::size_t a, std::size_t b) { phases->tail(a, b); });
        } else {
          SINKHOLE_DEM_OMP(omp barrier)  // the wall rows touch the grains of every slab
          clock.lap(phase_barrier_wait);
          if (!walls_.empty() && !Track) {  // shares of equal wall-candidate count (the floor's grains have most)
            EnergyTally dummy;
            const double w = wall_rows_per_grain, tt = static_cast<double>(T);
            wall_rows<Track>(wall_share_start(me / tt, w), wall_share_start((me + 1) / tt, w), dt, dummy);
          } else if (!walls_.empty()) {
            SINKHOLE_DEM_OMP(omp for schedule(static))
            for (std::ptrdiff_t b = 0; b < static_cast<std::ptrdiff_t>(nb); ++b) {
              EnergyTally dummy;
              EnergyTally& tally = Track ? wall_tally[static_cast<std::size_t>(b)] : dummy;
              const std::size_t first = static_cast<std::size_t>(b) * bs;
              wall_rows<Track>(first, std::min(n, first + bs), dt, tally);
            }
          }
        }
        clock.lap(phase_walls_kick);
      }
    }
    if (clocked) book_region(StepTiming::now() - region_begin, team, timed, balancing);
    if constexpr (Track) {
      EnergyTally sum;
      for (const auto& e : slab_tally_) sum += e;
      for (const auto& e : wall_tally) sum += e;
      ledger_.elastic_normal = sum.elastic_normal;
      ledger_.elastic_tangential = sum.elastic_tangential;
      ledger_.elastic_rolling = sum.elastic_rolling;
      ledger_.dissipated_viscous += sum.dissipated_viscous;
      ledger_.dissipated_friction += sum.dissipated_friction;
    }
  }

  // Slabs of one colour never share a grain, and a grain's contributions must arrive in colour
  // order (that fixes the bits for any thread count). Instead of a barrier after each colour, a
  // slab waits only for the slabs of lower colours that share grains with it: the same order per
  // grain, but a thread starts its next colour where its own slabs allow, so the threads' loads
  // balance over the whole loop rather than colour by colour (2 colours of 1e4 grains on a
  // lattice: 17% of the contact phase was waiting at the colour barrier). Slab s's rows touch
  // slabs s and s + 1, slab 0's also the last one across a periodic vertical side
  // (neighbor/cell_list.hpp), so s shares grains with s - 1 and s + 1, and with the wrap slab 0
  // with the last two slabs.
  // A wait that happens is booked as colour wait, the work before it as pairs.
  void wait_for_lower_colours(std::size_t s, std::uint64_t epoch, PhaseClock& clock) const {
    const std::size_t slabs = nl_.slab_start.size() - 1, colours = static_cast<std::size_t>(nl_.colours);
    const std::size_t last = slabs - 1, none = std::numeric_limits<std::size_t>::max();
    const bool wraps = colours == 3 && slabs >= 3;  // a periodic vertical side
    const std::size_t shares[4] = {s > 0 ? s - 1 : none, s < last ? s + 1 : none,
                                   wraps && s == 0 ? last : (wraps && s + 2 >= slabs ? 0 : none),
                                   wraps && s == 0 ? last - 1 : none};
    for (const std::size_t nb : shares)
      if (nb != none && nb % colours < s % colours && !slab_done(nb, epoch)) {
        clock.lap(phase_pairs);
        wait_for_slab(nb, epoch);
        clock.lap(phase_colour_wait);
      }
  }
  bool slab_done(std::size_t s, std::uint64_t epoch) const {
    return slab_done_.flags[s].load(std::memory_order_acquire) == epoch;
  }
  void wait_for_slab(std::size_t s, std::uint64_t epoch) const {
    for (int spin = 0; !slab_done(s, epoch); ++spin) {
      if (spin > 1000) std::this_thread::yield();  // another thread holds it (or shares our core)
    }
  }
  // Whether the rows that touch the grains of slab s are done this epoch: those of slabs s - 1
  // and s, and across a periodic vertical side slab 0's for the last slab.
  bool slab_grains_complete(std::size_t s, std::uint64_t epoch) const {
    const std::size_t slabs = nl_.slab_start.size() - 1;
    const bool wraps = nl_.colours == 3 && slabs >= 3;
    return slab_done(s, epoch) && (s == 0 || slab_done(s - 1, epoch)) && !(wraps && s + 1 == slabs && !slab_done(0, epoch));
  }
  // Runs f(lo, hi) over [a, b) cut at slab boundaries, each piece once the rows that touch its
  // grains are done (slab_grains_complete): first the pieces ready now, then the others as they
  // become so. In place of a barrier after the slabs, a thread whose share reaches into another's
  // slabs waits for those only; the time waited is booked as colour wait.
  template <class F>
  void when_grains_complete(std::size_t a, std::size_t b, std::uint64_t epoch, PhaseClock& clock, const F& f) const {
    const auto& start = nl_.slab_start;
    std::vector<std::size_t> later;  // slabs whose piece waits
    std::size_t s = static_cast<std::size_t>(std::upper_bound(start.begin(), start.end(), a) - start.begin()) - 1;
    const auto piece = [&](std::size_t k) { f(std::max<std::size_t>(a, start[k]), std::min<std::size_t>(b, start[k + 1])); };
    for (; s + 1 < start.size() && start[s] < b; ++s) {
      if (slab_grains_complete(s, epoch)) piece(s);
      else later.push_back(s);
    }
    for (const std::size_t k : later) {
      clock.lap(phase_walls_kick);
      while (!slab_grains_complete(k, epoch)) std::this_thread::yield();
      clock.lap(phase_colour_wait);
      piece(k);
    }
  }
  // The first grain of the share that starts at `fraction` of a loop over the grains that costs
  // one per wall candidate and per_grain per grain: the wall rows alone (wall_rows_per_grain: a
  // row without candidates costs two loads) or the fused step's tail, wall rows and closing kick
  // (tail_per_grain; measured on BM_Step's bed, a floor under 1e4 grains: 9 ns a grain, 21 ns a
  // candidate).
  static constexpr double wall_rows_per_grain = 0.1, tail_per_grain = 0.4;
  std::size_t wall_share_start(double fraction, double per_grain) const {
    const std::size_t n = p_.size();
    if (fraction >= 1.0) return n;
    const double target = (nl_.wall_offset[n] + per_grain * n) * fraction;
    std::size_t lo = 0, hi = n;  // the first i with wall_offset[i] + per_grain i >= target
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      if (nl_.wall_offset[mid] + per_grain * mid < target) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  }
  // After a contact region of `region` s on `team` threads: each thread's rest of the region
  // (starting, waiting at its end) into lap_, the region into the step timing, and every
  // balance_window regions the threads' shares moved toward equal times (thread_balance.hpp).
  void book_region(double region, std::size_t team, bool timed, bool balancing) {
    for (std::size_t t = 0; t < team; ++t) lap_[t].seconds[phase_fork_join] = std::max(0.0, region - lap_[t].in_region);
    if (timed) {
      if (timing_.threads.size() < static_cast<std::size_t>(threads_)) timing_.threads.resize(static_cast<std::size_t>(threads_));
      timing_.region_seconds += region;
      for (std::size_t t = 0; t < timing_.threads.size(); ++t)  // a thread not in the team waited throughout
        for (int p = 0; p < phase_count; ++p)
          timing_.threads[t].seconds[p] += t < team ? lap_[t].seconds[p] : (p == phase_fork_join ? region : 0.0);
    }
    if (!balancing) return;
    for (std::size_t t = 0; t < team; ++t)
      for (int p = 0; p < phase_count; ++p) balance_sum_[t].seconds[p] += lap_[t].seconds[p];
    if (++balance_regions_ < balance_window) return;
    const auto seconds_of = [&](StepPhase p) {
      std::vector<double> s(team);
      for (std::size_t t = 0; t < team; ++t) s[t] = balance_sum_[t].seconds[p];
      return s;
    };
    std::vector<double> owned(team, 0.0);  // the grain shares the slabs gave each thread
    const std::size_t slabs = nl_.slab_start.size() - 1, n = p_.size();
    for (std::size_t s = 0, k = 0; s < slabs; ++s) {
      const std::size_t mid = (static_cast<std::size_t>(nl_.slab_start[s]) + nl_.slab_start[s + 1]) / 2;
      while (k + 1 < team && mid >= slab_shares_.start(k + 1, n)) ++k;
      owned[k] += static_cast<double>(nl_.slab_start[s + 1] - nl_.slab_start[s]) / static_cast<double>(n);
    }
    drift_shares_.rebalance(seconds_of(phase_drift));
    slab_shares_.rebalance(seconds_of(phase_pairs), &owned);
    // the tail follows the slabs without a barrier: its shares make up for the slabs' imbalance
    const std::vector<double> pairs = seconds_of(phase_pairs);
    tail_shares_.rebalance(seconds_of(phase_walls_kick), nullptr, &pairs);
    balance_sum_.assign(team, ThreadPhaseTimes{});
    balance_regions_ = 0;
  }
  // Thread me's slabs in the order it processes them: by colour; within colour 0 the slabs next
  // to another thread's first (others wait for them), within higher colours those last (they wait
  // for others).
  template <class Owner>
  std::vector<std::size_t> slab_schedule(std::size_t T, std::size_t me, const Owner& owner) const {
    const std::size_t slabs = nl_.slab_start.size() - 1, colours = static_cast<std::size_t>(nl_.colours);
    const std::size_t far = slabs + 1;
    std::vector<std::size_t> mine, gap(slabs, far);  // gap: distance to the nearest slab of another thread
    for (std::size_t s = 0, last = far; s < slabs; ++s) {
      if (owner(s, T) != me) last = s;
      else if (last != far) gap[s] = s - last;
    }
    for (std::size_t s = slabs, last = far; s-- > 0;) {
      if (owner(s, T) != me) last = s;
      else if (last != far) gap[s] = std::min(gap[s], last - s);
      if (owner(s, T) == me) mine.push_back(s);
    }
    std::sort(mine.begin(), mine.end(), [&](std::size_t a, std::size_t b) {
      const std::size_t ca = a % colours, cb = b % colours;
      if (ca != cb) return ca < cb;
      if (gap[a] != gap[b]) return ca == 0 ? gap[a] < gap[b] : gap[a] > gap[b];
      return a < b;
    });
    return mine;
  }

  template <bool Track, bool Periodic>
  void pair_rows(std::size_t begin, std::size_t end, double dt, EnergyTally& tally) {
    const VecD* __restrict x = p_.position.data();
    const VecD* __restrict v = p_.velocity.data();
    const SpinD* __restrict w = p_.spin.data();
    VecD* __restrict f = p_.force.data();
    SpinD* __restrict t = p_.torque.data();
    const double* __restrict r = p_.radius.data();
    const double* __restrict im = p_.inv_mass.data();
    const std::uint32_t* __restrict off = nl_.offset.data();
    const std::uint32_t* __restrict nb = nl_.neighbor.data();
    History* __restrict hist = nl_.history.data();
    const VecD period = nl_.period, half_period = half_periods();
    ContactKinematics<Dim> k{};
    for (std::size_t i = begin; i < end; ++i) {
      const std::uint32_t kb = off[i], ke = off[i + 1];
      if (kb == ke) continue;
      const VecD xi = x[i];
      const VecD vi = v[i];
      const SpinD wi = w[i];
      const double ri = r[i];
      const double imi = im[i];
      VecD fi = VecD::Zero();
      SpinD ti = zero_spin<Dim>();
      for (std::uint32_t q = kb; q < ke; ++q) {
        const std::uint32_t j = nb[q];
        VecD d = xi - x[j];
        if constexpr (Periodic) minimum_image(d, period, half_period);
        const double rj = r[j];
        const double rs = ri + rj;
        const double d2 = d.squaredNorm();
        if (d2 >= rs * rs) {
          if constexpr (Track) tally.dissipated_friction += law_.released_energy(hist[q]);
          hist[q] = History{};
          continue;
        }
        if (!pair_kinematics(k, d, d2, ri, rj, imi, im[j], vi, v[j], wi, w[j])) continue;
        VecD fij;
        SpinD tii, tjj;
        ContactDashpot<Dim> dash;
        law_.template evaluate<Track>(k, hist[q], dt, tally, fij, tii, tjj, dash);
        fi += fij;
        f[j] -= fij;
        ti += tii;
        t[j] += tjj;
        if constexpr (Track) {  // same colouring as f: no write conflicts
          dash_f_[i] += dash.force_i;
          dash_f_[j] -= dash.force_i;
          dash_t_[i] += dash.torque_i;
          dash_t_[j] += dash.torque_j;
          slip_f_[i] += dash.slip_force_i;
          slip_f_[j] -= dash.slip_force_i;
          slip_t_[i] += dash.slip_torque_i;
          slip_t_[j] += dash.slip_torque_j;
        }
      }
      f[i] += fi;
      t[i] += ti;
    }
  }

  // The fast path of the linear law without energy tracking (contact/linear_batch.hpp): the
  // rows' pairs are sorted into batches of contacts (no branch on contact: a pair apart has its
  // history cleared by a multiply by 0 or 1; where nearly all touch, behind a predicted branch),
  // each batch is evaluated by the vectorized kernel, and its
  // forces are added in batch order -- a fixed order per slab, so thread-count independent.
  // The kernel's inputs are staged after the sort, contact by contact (StagedContacts::stage),
  // or with StageInSort by the sort itself, for every listed pair (overwritten when the pair is
  // apart): that saves reloading grain i's data and the pair's indices, but costs a pair apart
  // its loads and stores -- 6% faster on the settled lattice of BM_Step (99% of the listed pairs
  // touch), 1.45x slower on the peers' S1 bed (docs/dem.md). Returns the share of listed pairs
  // that touch, from which the caller picks the next step's way per slab.
  static constexpr double stage_in_sort_above = 0.9;
  template <bool Periodic, bool StageInSort>
  double pair_rows_batched(std::size_t begin, std::size_t end, double dt) {
    const VecD* __restrict x = p_.position.data();
    const VecD* __restrict v = p_.velocity.data();
    constexpr int spin_components = ContactBatch<Dim>::spin_dim;
    const double* __restrict w = reinterpret_cast<const double*>(p_.spin.data());  // spin_components a grain
    const double* __restrict im = p_.inv_mass.data();
    VecD* __restrict f = p_.force.data();
    SpinD* __restrict t = p_.torque.data();
    const double* __restrict r = p_.radius.data();
    const std::uint32_t* __restrict off = nl_.offset.data();
    const std::uint32_t* __restrict nb = nl_.neighbor.data();
    History* __restrict hist = nl_.history.data();
    const VecD period = nl_.period, half_period = half_periods();
    const bool sqrt_mass = law_.normal.damping.mode() == ViscousDamping::Mode::restitution ||
                           law_.tangential.damping.mode() == ViscousDamping::Mode::restitution;
    ContactBatch<Dim> b;  // on the stack: one per thread
    StagedContacts<Dim> staged;
    std::size_t touched = 0;
    auto flush = [&]() {
      if (b.count == 0) return;  // (also: no row of `staged` is read before the sort wrote it)
      auto evaluate = [&](const auto& in) {
        if (sqrt_mass) evaluate_linear_batch<true>(law_, b, in, dt, kernel_isa_);
        else evaluate_linear_batch<false>(law_, b, in, dt, kernel_isa_);
      };
      if constexpr (gather_contact_inputs) {
        evaluate(GatheredContacts<Dim, History>(b, x, p_.velocity.data(), p_.spin.data(), r, p_.inv_mass.data(), hist,
                                                period, half_period));
      } else {
        if constexpr (!StageInSort)
          staged.template stage<true>(b, x, p_.velocity.data(), p_.spin.data(), r, p_.inv_mass.data(), hist, period, half_period);
        evaluate(staged);
      }
      for (std::uint32_t c = 0; c < b.count; ++c) {
        const std::uint32_t i = b.i[c], j = b.j[c];
        for (int a = 0; a < Dim; ++a) {
          hist[b.q[c]].t[a] = b.history[a][c];
          f[i][a] += b.force[a][c];
          f[j][a] -= b.force[a][c];
        }
        if constexpr (Dim == 3) {
          for (int a = 0; a < 3; ++a) {
            t[i][a] += b.torque_i[a][c];
            t[j][a] += b.torque_j[a][c];
          }
        } else {
          t[i] += b.torque_i[0][c];
          t[j] += b.torque_j[0][c];
        }
      }
      touched += b.count;
      b.count = 0;
    };
    double per[Dim], half[Dim];
    for (int a = 0; a < Dim; ++a) {
      per[a] = period[a];
      half[a] = half_period[a];
    }
    // the batch's count and grain i's position in locals: as struct members they went through
    // memory on every pair (the stores into b's rows may alias them), a store-to-load chain
    std::uint32_t count = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const std::uint32_t kb = off[i], ke = off[i + 1];
      double xi[Dim], vi[Dim], si[spin_components];
      for (int a = 0; a < Dim; ++a) xi[a] = x[i][a];
      for (int a = 0; a < Dim; ++a) vi[a] = v[i][a];
      for (int a = 0; a < spin_components; ++a) si[a] = w[spin_components * i + a];
      const double ri = r[i], imi = im[i];
      for (std::uint32_t q = kb; q < ke; ++q) {
        const std::uint32_t j = nb[q];
        // the separation in registers (minimum_image on a VecD went through the stack, and the
        // partial stores stalled the reload: about half of this loop's time)
        double d2 = 0.0;
        for (int a = 0; a < Dim; ++a) {
          double d = xi[a] - x[j][a];
          if constexpr (Periodic) d = minimum_image_select(d, per[a], half[a]);
          d2 += d * d;
          if constexpr (!gather_contact_inputs) staged.put_separation(a, count, d);  // kept if touching
        }
        const double rj = r[j], rs = ri + rj;
        const bool touching = d2 < rs * rs;
        if constexpr (!gather_contact_inputs && StageInSort) {
          double vj[Dim], sj[spin_components];
          for (int a = 0; a < Dim; ++a) vj[a] = v[j][a];
          for (int a = 0; a < spin_components; ++a) sj[a] = w[spin_components * j + a];
          staged.put_rest(count, vi, si, ri, imi, vj, sj, rj, im[j], hist[q].t.data());
        }
        if constexpr (StageInSort) {  // nearly every pair touches: a predicted branch, no store
          if (!touching) hist[q].keep_if(false);  // (the multiply by 0 of the other way: the same bits)
        } else {
          hist[q].keep_if(touching);
        }
        b.i[count] = static_cast<std::uint32_t>(i);
        b.j[count] = j;
        b.q[count] = q;
        count += touching ? 1u : 0u;
        if (count == ContactBatch<Dim>::capacity) {
          b.count = count;
          flush();
          count = 0;
        }
      }
    }
    b.count = count;
    flush();
    const std::uint32_t listed = off[end] - off[begin];
    return listed ? static_cast<double>(touched) / listed : 1.0;
  }

  template <bool Track>
  void wall_rows(std::size_t begin, std::size_t end, double dt, EnergyTally& tally) {
    ContactKinematics<Dim> k{};
    for (std::size_t i = begin; i < end; ++i) {
      const std::uint32_t kb = nl_.wall_offset[i], ke = nl_.wall_offset[i + 1];
      if (kb == ke || p_.inv_mass[i] == 0.0) continue;
      const VecD xi = p_.position[i];
      const double ri = p_.radius[i];
      for (std::uint32_t q = kb; q < ke; ++q) {
        const Wall<Dim>& wall = walls_[nl_.wall_index[q]];
        VecD nrm = VecD::Zero();
        const double s = wall.gap(xi, nrm);
        if (s >= ri) {
          if constexpr (Track) tally.dissipated_friction += wall_law_.released_energy(nl_.wall_history[q]);
          nl_.wall_history[q] = History{};
          continue;
        }
        k.n = nrm;
        k.overlap = ri - s;
        k.r_eff = ri;
        k.m_eff = p_.mass[i];
        k.lever_i = ri;
        k.lever_j = 0.0;
        k.inv_mass_i = p_.inv_mass[i];
        k.inv_mass_j = 0.0;
        const VecD vrel = p_.velocity[i] - spin_cross(SpinD(ri * p_.spin[i]), k.n);
        k.vn = vrel.dot(k.n);
        k.vt = vrel - k.vn * k.n;
        if constexpr (Law::has_rolling) k.w_rel = p_.spin[i];
        VecD fij;
        SpinD tii, tjj;
        ContactDashpot<Dim> dash;
        wall_law_.template evaluate<Track>(k, nl_.wall_history[q], dt, tally, fij, tii, tjj, dash);
        p_.force[i] += fij;
        p_.torque[i] += tii;
        if constexpr (Track) {
          dash_f_[i] += dash.force_i;
          dash_t_[i] += dash.torque_i;
          slip_f_[i] += dash.slip_force_i;
          slip_t_[i] += dash.slip_torque_i;
        }
      }
    }
  }

  // Effects' forces, local damping, then (Kick) the velocity update by dt/2 (Verlet) or dt and
  // the drift (symplectic Euler, Drift).
  template <bool Kick, bool Drift, class... Effects>
  void finish(Effects&... effects) {
    const std::size_t n = p_.size();
    const bool track = settings_.track_energy && Kick;
    const std::size_t bs = loop_block(track), nb = (n + bs - 1) / bs;
    if (track) block_acc_.assign(4 * nb, 0.0);
    double md2 = 0.0;
    std::size_t bad = std::numeric_limits<std::size_t>::max();
    const std::ptrdiff_t nbb = static_cast<std::ptrdiff_t>(nb);
    SINKHOLE_DEM_OMP(omp parallel for num_threads(threads_) if(threads_ > 1 && n > parallel_threshold) schedule(static) reduction(max: md2) reduction(min: bad))
    for (std::ptrdiff_t b = 0; b < nbb; ++b) {
      const std::size_t lo = static_cast<std::size_t>(b) * bs;
      finish_range<Kick, Drift>(lo, std::min(n, lo + bs), track, track ? &block_acc_[4 * static_cast<std::size_t>(b)] : nullptr,
                                md2, bad, effects...);
    }
    if constexpr (Drift) max_disp2_ = md2;
    if (track)
      for (std::size_t b = 0; b < nb; ++b) {
        ledger_.dissipated_local += block_acc_[4 * b];
        ledger_.external_work += block_acc_[4 * b + 1];
        ledger_.dissipated_viscous += block_acc_[4 * b + 2];
        ledger_.dissipated_friction += block_acc_[4 * b + 3];
      }
    record_fault(bad);
  }

  // finish on grains [lo, hi): md2 and bad are maxed / minned in, acc (with track) receives the
  // range's local dissipation, external work, dashpot and slip losses.
  // (inlined into its callers: as a function of its own GCC stopped inlining the effects' forces)
  template <bool Kick, bool Drift, class... Effects>
  SINKHOLE_DEM_INLINE void finish_range(std::size_t lo, std::size_t hi, bool track, double* acc, double& md2, std::size_t& bad,
                    Effects&... effects) {
    const double alpha = settings_.local_damping;
    const double dt = dt_;
    const double kick = Drift ? dt_ : 0.5 * dt_;
    const double skin2 = settings_.skin * settings_.skin;
    double diss = 0.0, work = 0.0, visc = 0.0, slip = 0.0;
    for (std::size_t c0 = lo; c0 < hi; c0 += finish_chunk) {
      const std::size_t c1 = std::min(hi, c0 + finish_chunk);
      // Without energy sums, the effects and the local damping go first, chunk by chunk
      // (cache-resident), the damping as a flat loop over the components, which vectorizes
      // (the per-grain form did not: 10 ns a grain). The same operations in the same order.
      if (!track) {
        if constexpr (sizeof...(Effects) > 0)
          for (std::size_t i = c0; i < c1; ++i) {
            VecD fe = VecD::Zero();
            SpinD te = zero_spin<Dim>();
            (add_force_one(effects, i, fe, te), ...);
            p_.force[i] += fe;
            p_.torque[i] += te;
          }
        if (alpha > 0.0) {
          constexpr std::size_t S = Dim == 3 ? 3 : 1;
          static_assert(sizeof(VecD) == Dim * sizeof(double) && sizeof(SpinD) == S * sizeof(double));
          damp_components(kernel_isa_, p_.force[c0].data(), p_.velocity[c0].data(), Dim * (c1 - c0), alpha);
          damp_components(kernel_isa_, reinterpret_cast<double*>(&p_.torque[c0]),
                          reinterpret_cast<const double*>(&p_.spin[c0]), S * (c1 - c0), alpha);
        }
      }
      for (std::size_t i = c0; i < c1; ++i) {
        VecD& f = p_.force[i];
        SpinD& t = p_.torque[i];
        VecD& v = p_.velocity[i];
        SpinD& w = p_.spin[i];
        // Energy bookkeeping: in velocity Verlet the work of a force F_n over the steps is
        // exactly sum F_n . v_n dt with the synchronised velocity v_n (the mean of the half-step
        // velocities around it), so the effects' work, the local damping and the contact
        // dashpots (summed per grain in dash_f_: the pair sum of F_d . v_rel) are booked with
        // v after the kick.
        VecD fe = VecD::Zero();
        SpinD te = zero_spin<Dim>();
        if constexpr (sizeof...(Effects) > 0) {
          if (track) {
            (add_force_one(effects, i, fe, te), ...);
            f += fe;
            t += te;
          }
        }
        VecD floc = VecD::Zero();
        SpinD tloc = zero_spin<Dim>();
        if (track && alpha > 0.0) {  // branch-free signs: the velocities of a settled bed are noise
          for (int a = 0; a < Dim; ++a) floc[a] = -alpha * std::abs(f[a]) * sign_of(v[a]);
          if constexpr (Dim == 2) {
            tloc = -alpha * std::abs(t) * sign_of(w);
          } else {
            for (int a = 0; a < 3; ++a) tloc[a] = -alpha * std::abs(t[a]) * sign_of(w[a]);
          }
          f += floc;
          t += tloc;
        }
        if (!(finite_probe(f) + finite_probe(t) == 0.0)) bad = std::min(bad, i);
        if constexpr (Kick) {
          v += (kick * p_.inv_mass[i]) * f;
          w += (kick * p_.inv_inertia[i]) * t;
        }
        if (track) {
          work += (fe.dot(v) + spin_dot(te, w)) * dt;
          diss -= (floc.dot(v) + spin_dot(tloc, w)) * dt;
          visc -= (dash_f_[i].dot(v) + spin_dot(dash_t_[i], w)) * dt;  // contact dashpots
          slip -= (slip_f_[i].dot(v) + spin_dot(slip_t_[i], w)) * dt;
        }
        if constexpr (Drift) {
          const VecD dx = dt * v;
          p_.position[i] += dx;
          md2 = std::max(md2, (p_.position[i] - nl_.reference_position[i]).squaredNorm());
          if (!(dx.squaredNorm() <= skin2 && finite_probe(p_.position[i]) == 0.0)) bad = std::min(bad, i);
        }
      }
    }
    if (track) {
      acc[0] = diss;
      acc[1] = work;
      acc[2] = visc;
      acc[3] = slip;
    }
  }

  // A non-finite force, torque, velocity or position found at grain `bad` (none: the maximum):
  // kept as the step's pending error, thrown at its end.
  void record_fault(std::size_t bad) {
    if (bad != std::numeric_limits<std::size_t>::max() && pending_error_.empty()) {
      Fault fl{bad, 3};
      if (!p_.force[bad].allFinite()) fl.what = 3;
      else if (!spin_finite(p_.torque[bad])) fl.what = 4;
      else if (!p_.velocity[bad].allFinite()) fl.what = 1;
      else if (!p_.position[bad].allFinite()) fl.what = 2;
      else fl.what = 6;
      try {
        throw_fault(fl, false);
      } catch (const Error& e) {
        pending_error_ = e.what();
      }
    }
  }

  // Grains whose centre passed an eroding wall's defect: found by a parallel scan for the first
  // (a step rarely has one), then collected in index order from there.
  void erode() {
    eroding_.clear();
    for (std::size_t w = 0; w < walls_.size(); ++w)
      if (walls_[w].erodes()) eroding_.push_back(w);
    if (eroding_.empty()) return;
    const std::size_t n = p_.size(), none = std::numeric_limits<std::size_t>::max();
    const auto passed_wall = [&](std::size_t i) {
      for (std::size_t w : eroding_)
        if (walls_[w].passed(p_.position[i])) return w;
      return none;
    };
    std::size_t first = none;
    const std::ptrdiff_t nn = static_cast<std::ptrdiff_t>(n);
    SINKHOLE_DEM_OMP(omp parallel for num_threads(threads_) if(threads_ > 1 && n > parallel_threshold) schedule(static) reduction(min: first))
    for (std::ptrdiff_t si = 0; si < nn; ++si)
      if (passed_wall(static_cast<std::size_t>(si)) != none) first = std::min(first, static_cast<std::size_t>(si));
    if (first == none) return;
    std::vector<std::pair<std::size_t, std::size_t>> hits;  // (grain index, wall)
    for (std::size_t i = first; i < n; ++i)
      if (const std::size_t w = passed_wall(i); w != none) hits.emplace_back(i, w);
    std::vector<std::size_t> to_remove;
    for (const auto& [i, w] : hits) {
      ErosionEvent<Dim> e;
      e.time = time_;
      e.step = step_;
      e.id = p_.id[i];
      e.tag = p_.tag[i];
      e.radius = p_.radius[i];
      e.volume = sphere_volume(p_.radius[i]);
      e.mass = p_.mass[i];
      e.position = p_.position[i];
      e.velocity = p_.velocity[i];
      e.wall = w;
      erosion_log_.push_back(e);
      const double ke = 0.5 * p_.mass[i] * p_.velocity[i].squaredNorm() + 0.5 * p_.inertia[i] * spin_norm2(p_.spin[i]);
      ErosionAction act = erosion_handler_ ? erosion_handler_(e, p_, i) : ErosionAction::remove;
      if (act == ErosionAction::remove) {
        to_remove.push_back(i);
        ledger_.removed += ke;
      } else {
        const double ke2 = 0.5 * p_.mass[i] * p_.velocity[i].squaredNorm() + 0.5 * p_.inertia[i] * spin_norm2(p_.spin[i]);
        ledger_.removed += ke - ke2;
      }
      dirty_ = true;
    }
    for (auto it = to_remove.rbegin(); it != to_remove.rend(); ++it) p_.remove_at(*it);
  }

  template <class E>
  bool pre_force_needed(const E& e) const {
    if constexpr (!HasPreForce<E, System>) return false;
    else if constexpr (HasPreForceQuery<E>) return e.needs_pre_force();
    else return true;
  }
  template <class E>
  void pre_force_one(E& e) {
    if constexpr (HasPreForce<E, System>) e.pre_force(*this);
  }
  template <class E>
  void post_step_one(E& e) {
    if constexpr (HasPostStep<E, System>) e.post_step(*this);
  }
  template <class E>
  void add_force_one(const E& e, std::size_t i, VecD& f, SpinD& t) const {
    if constexpr (HasAddForce<E, Dim>) e.add_force(p_, i, f, t);
  }
};

}  // namespace sinkhole::dem
