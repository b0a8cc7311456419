#pragma once
// guo-run4 (Ch. 5, Guo et al. 2013a Run 4) composed from System + DarcyCoupling + SupplyLayer,
// for the coupling validation, its short variant and bench_coupling (until the scene runner lands).
//
// Geometry (Fig. 5.1/5.2 are not in the text; chosen here): a box x in [0, 30], y in [0, 25],
// z in [0, 30] mm; the lateral orifice is a 10 mm square (Fig. 5.1's black square) in the wall
// x = 0, centred at y = 12.5 mm (the section of Fig. 5.6) and z = 7.5 mm (its lower edge 2.5 mm
// above the floor). Grains: the settled bed of 7,247 spheres of 1.5 mm, 2650 kg/m^3 (Table 5.1)
// from benchmarks/peers/data/s1_packed.data.gz (top 29.5 mm, porosity about 0.4). Contacts:
// Table 5.1 (kn = ks = 1e8 N/m, mu = 0.5 grains and walls, local damping 0.1), stiffness
// overridable. Water: constant level 20 mm above the sand (head boundary on the top face of the
// grid, datum z = 0), the orifice faces at zero pressure, k0 = 0.025 m/s at n0 = 0.4 with
// k = k0 f(e)/f(e0) (Sec. 5.2.3), the Darcy-consistent closure, exchanges every 0.01 s. The supply
// layer re-inserts every eroded grain in z in [30, 34] mm, tagged `supplied`.
//
// Measured (see Run::sample): sand rate as solid volume (eroded grains' volume per time; bulk =
// solid / (1 - 0.4)), water rate Q_w at the orifice, largest pore Re, and the erosion angle: the
// slope of the boundary between original and supplied grains (Fig. 5.10), the scene runner's
// fit (dem::erosion_angle_deg): the lowest supplied grain per 2 d column of x, between the
// orifice's centre height and 2 d below the highest original grain. (Until 2026-12-25 the
// harness fitted the top original grain per 1.5 mm column of the section |y - 12.5 mm| < 5 mm
// over x in [D/2 + d, 30 mm - d], which left out the steep part next to the orifice.)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <sinkhole/coupling.hpp>
#include <sinkhole/darcy/flow.hpp>
#include <sinkhole/dem.hpp>
#include <sinkhole/io/lammps_data.hpp>

namespace guo {
using namespace sinkhole;

inline constexpr double Lx = 0.030, Ly = 0.025, Hz = 0.030;  // box (m)
inline constexpr double D = 0.010, y_o = 0.0125, z_o = 0.0075;  // orifice side and centre
inline constexpr double water_above = 0.020;                   // m above the sand (Run 4)
inline constexpr double n0 = 0.4;                              // Table 5.1 porosity
inline constexpr double d_p = 1.5e-3;                          // grain diameter (Table 5.1)

struct Params {
  double stiffness = 1e8;     // N/m, kn = ks (Table 5.1)
  double safety = 0.2;        // dt = safety sqrt(m / k)
  bool wet = true;            // false: the dry discharge of the same geometry (no fluid)
  double interval = 0.01;     // s, coupling interval (Appendix B)
  double cell = 2.5e-3;       // m, Darcy cell (12 x 10 x 12)
  int threads = 1;
  std::string data;           // the start state (.data or .data.gz); empty = the committed S1 bed
  double nudge = 0.0;         // m: grain nudge_at moved along x (a chaos-floor run)
  double nudge_at = 0.5;      // which grain: this fraction of the start state's grain list
  coupling::PorosityMethod porosity = coupling::PorosityMethod::exact;  // the grains -> cells map
  double measurement_radius = 0.0;  // m, Appendix B's sphere (porosity = measurement_sphere); 0 = the cell's volume
  double tolerance = 1e-10;   // Darcy solve, relative residual
  double forchheimer = 0.0;   // Ergun's c_E of the non-Darcy law (darcy/forchheimer.hpp); 0 = Darcy's law
  bool relative_flux = false; // the Darcy-consistent force on the flux relative to each grain (the water damps it)
  // The thesis's integrator (PFC's plain velocity Verlet), as the built-in scene file: the
  // contact-edge correction (docs/dem.md) made the 0.05 s cost run 28% slower (77 s against
  // 60 s at 3e7 N/m, safety 0.5, two threads) and is about undamped energy, not this flow.
  bool edge_correction = false;
};

/// The committed start state (decompressed through gzip).
inline io::LammpsData read_start_state(const std::string& path) {
  if (path.size() < 3 || path.compare(path.size() - 3, 3, ".gz") != 0) return io::read_lammps_data_file(path);
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(("gzip -dc '" + path + "'").c_str(), "r"), pclose);
  require(pipe != nullptr, "guo-run4: cannot run gzip on " + path);
  std::string text;
  char buf[1 << 16];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe.get())) > 0;) text.append(buf, n);
  require(!text.empty(), "guo-run4: " + path + " is empty or not gzip");
  std::istringstream in(text);
  return io::read_lammps_data(in, path);
}

struct Sample {
  double t = 0, eroded = 0, sand_rate = 0, water_rate = 0, max_re = 0, kinetic = 0;
  double erosion_angle = std::nan("");  // deg, when the boundary can be fitted
  std::size_t grains = 0, supplied_in_domain = 0;
};

/// The scene and its measurements.
class Run {
public:
  using Coupling = coupling::DarcyCoupling<Cartesian<3>, coupling::DarcyConsistent>;

  explicit Run(const Params& P) : P_(P) {
    const std::string path = P.data.empty() ? std::string(SINKHOLE_SOURCE_DIR "/benchmarks/peers/data/s1_packed.data.gz") : P.data;
    const auto data = read_start_state(path);
    auto law = dem::table_5_1_law<3>();
    law.normal.kn = law.tangential.ks = P.stiffness;
    law.normal.edge_correction = P.edge_correction;
    dem::SystemSettings ss;
    ss.threads = P.threads;
    ss.local_damping = 0.1;
    ss.safety = P.safety;  // a chosen step: the guard still refuses above the limit
    sys_ = std::make_unique<dem::System<3>>(law, law, dem::Domain<3>{}, ss);
    const auto nudged = static_cast<std::size_t>(P.nudge_at * static_cast<double>(data.size()));
    for (std::size_t i = 0; i < data.size(); ++i)
      sys_->add_grain({data.x[i] + (i == nudged ? P.nudge : 0.0), data.y[i], data.z[i]}, 0.5 * data.diameter[i],
                      data.density[i]);
    sys_->add_wall(dem::Wall<3>::plane({0, 0, 0}, {0, 0, 1}));
    sys_->add_wall(dem::Wall<3>::plane_with_orifice({0, 0, 0}, {1, 0, 0}, {0, y_o, z_o}, {dem::DefectShape::square, D},
                                                    {0, 1, 0}));
    sys_->add_wall(dem::Wall<3>::plane({Lx, 0, 0}, {-1, 0, 0}));
    sys_->add_wall(dem::Wall<3>::plane({0, 0, 0}, {0, 1, 0}));
    sys_->add_wall(dem::Wall<3>::plane({0, Ly, 0}, {0, -1, 0}));
    sys_->set_time_step(sys_->auto_time_step(P.safety));
    supply_ = dem::SupplyLayer<3>(Vec<3>(0, 0, Hz), Vec<3>(Lx, Ly, Hz + 4e-3));
    supply_.start(*sys_);
    initial_ = sys_->size();
    if (P.wet) {
      const int cx = static_cast<int>(std::lround(Lx / P.cell)), cy = static_cast<int>(std::lround(Ly / P.cell)),
                cz = static_cast<int>(std::lround(Hz / P.cell));
      flow_ = std::make_unique<darcy::Flow<Cartesian<3>>>(
          darcy::Grid<Cartesian<3>>::uniform(Cartesian<3>{}, {0, 0, 0}, {Lx, Ly, Hz}, {cx, cy, cz}));
      const auto top = flow_->boundary().add_head("water", darcy::Side{2, true}, Hz + water_above);
      flow_->boundary().add_defect("orifice", darcy::Side{0, false}, [](const Vec<3>& x) {
        return std::abs(x.y() - y_o) < 0.5 * D && std::abs(x.z() - z_o) < 0.5 * D;
      }, 0.0);
      Coupling::Settings cs;
      cs.interval = P.interval;
      cs.porosity.threads = P.threads;
      cs.porosity.method = P.porosity;
      cs.porosity.measurement_radius = P.measurement_radius;
      cs.solver.tolerance = P.tolerance;
      cs.law = {0.025, n0};
      cs.forchheimer = P.forchheimer;
      cs.relative_flux = P.relative_flux;
      cs.top_patch = top;
      cs.warn = [this](const std::string& w) { warnings_.push_back(w); };
      fluid_ = std::make_unique<Coupling>(*flow_, cs);
    }
  }

  dem::System<3>& system() { return *sys_; }
  Coupling* fluid() { return fluid_.get(); }
  const std::vector<Sample>& samples() const { return samples_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  dem::GrainLedger ledger() const { return supply_.ledger(*sys_); }
  double time_step() const { return sys_->time_step(); }

  /// Steps for `duration` seconds, sampling every `every` seconds (the coupling interval).
  void advance(double duration, double every = 0.01) {
    const double t_end = sys_->time() + duration, dt = sys_->time_step();
    double next = sys_->time() + every;
    while (sys_->time() < t_end - 0.5 * dt) {
      step();
      if (sys_->time() >= next - 0.5 * dt) {
        sample();
        next += every;
      }
    }
  }
  void step() {
    if (fluid_) sys_->step(gravity_, supply_, *fluid_);
    else sys_->step(gravity_, supply_);
  }

  /// Sand rate (solid m^3/s): least-squares slope of the eroded volume over [t0, t1]; water rate:
  /// mean Q_w of the samples in the window.
  std::pair<double, double> rates(double t0, double t1) const {
    double st = 0, sv = 0, stt = 0, stv = 0, sq = 0;
    int n = 0;
    for (const auto& s : samples_)
      if (s.t >= t0 - 1e-12 && s.t <= t1 + 1e-12) {
        st += s.t, sv += s.eroded, stt += s.t * s.t, stv += s.t * s.eroded, sq += s.water_rate, ++n;
      }
    if (n < 2) return {0.0, n ? sq / n : 0.0};
    const double slope = (n * stv - st * sv) / (n * stt - st * st);
    return {slope, sq / n};
  }

  /// Erosion angle (deg) of the original/supplied boundary, the scene runner's fit
  /// (dem::erosion_angle_deg, distance from the orifice's wall x = 0); nullopt when too few
  /// columns qualify.
  std::optional<double> erosion_angle() const {
    const double a = dem::erosion_angle_deg<3>(sys_->particles(), [](const Vec<3>& x) { return x.x(); }, d_p, Lx, z_o);
    if (std::isnan(a)) return std::nullopt;
    return a;
  }

  /// CSV time series (the columns of the timeseries.csv that apply here).
  void write_csv(const std::string& path) const {
    std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "w"), std::fclose);
    require(f != nullptr, "guo-run4: cannot write " + path);
    std::fprintf(f.get(), "time_s,eroded_solid_m3,sand_rate_solid_m3_s,water_rate_m3_s,max_re,kinetic_J,grains,supplied_in_domain,"
                          "erosion_angle_deg\n");
    for (const auto& s : samples_)
      std::fprintf(f.get(), "%.6g,%.9g,%.6g,%.6g,%.4g,%.6g,%zu,%zu,%.4g\n", s.t, s.eroded, s.sand_rate, s.water_rate, s.max_re,
                   s.kinetic, s.grains, s.supplied_in_domain, s.erosion_angle);
  }

  /// Grains as "x y z tag" (m; tag 0 original, 1 supplied) for a snapshot figure.
  void write_grains(const std::string& path) const {
    std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "w"), std::fclose);
    require(f != nullptr, "guo-run4: cannot write " + path);
    const auto& p = sys_->particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      std::fprintf(f.get(), "%.6g %.6g %.6g %d\n", p.position[i].x(), p.position[i].y(), p.position[i].z(),
                   p.tag[i] == dem::GrainTag::supplied ? 1 : 0);
  }

private:
  Params P_;
  std::unique_ptr<dem::System<3>> sys_;
  std::unique_ptr<darcy::Flow<Cartesian<3>>> flow_;
  std::unique_ptr<Coupling> fluid_;
  dem::SupplyLayer<3> supply_;
  dem::Gravity<3> gravity_;
  std::vector<Sample> samples_;
  std::vector<std::string> warnings_;
  std::size_t initial_ = 0;

  void sample() {
    Sample s;
    s.t = sys_->time();
    s.eroded = sys_->eroded_volume();
    const double prev_t = samples_.empty() ? 0.0 : samples_.back().t, prev_v = samples_.empty() ? 0.0 : samples_.back().eroded;
    s.sand_rate = s.t > prev_t ? (s.eroded - prev_v) / (s.t - prev_t) : 0.0;
    if (fluid_) {
      s.water_rate = fluid_->last_exchange().defect_flow;
      s.max_re = fluid_->last_exchange().max_reynolds;
    }
    const auto e = sys_->energy();
    s.kinetic = e.kinetic_translational + e.kinetic_rotational;
    s.grains = sys_->size();
    for (auto t : sys_->particles().tag) s.supplied_in_domain += t == dem::GrainTag::supplied;
    if (auto a = erosion_angle()) s.erosion_angle = *a;
    samples_.push_back(s);
  }
};
}  // namespace guo
