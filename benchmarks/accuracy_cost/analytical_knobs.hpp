#pragma once
// Accuracy-versus-cost sweeps of the analytical knobs (issue 7, first rows of
// docs/accuracy-cost.md). Each sweep writes one CSV under <out>/<knob>.csv with the columns
//   method, knob_value, error, reference, wall_seconds, work_units
// (wall_seconds: wall time per call, measured by repeating the call for at least `min_time`
// seconds; work_units: the knob's own work count — integrand evaluations, series terms,
// quadrature points, Lambert iterations = 1 call). '#' lines describe the knob, the error
// measure and the reference; gnuplot skips them.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <sinkhole/analytical/free_fall_arch.hpp>
#include <sinkhole/analytical/jet_onset.hpp>
#include <sinkhole/analytical/kinematic_velocity.hpp>
#include <sinkhole/analytical/stokes_discharge.hpp>

namespace sinkhole::accuracy_cost {

struct KnobOptions {
  std::filesystem::path out_dir = "results/accuracy_cost";
  bool quick = false;
  int threads = 1;          // OpenMP threads of the guo-run4 rows (guo_knobs.hpp)
  double guo_window = 0.0;  // s, the guo-run4 rows' window; 0 = 0.05 (quick: 0.01)
  double min_time() const { return quick ? 0.002 : 0.02; }  // seconds per timing trial (5 trials)
};

/// Wall seconds per call of f: the call is repeated until at least min_time has passed, five
/// times over, and the fastest of the five is kept (robust against other jobs on a shared machine).
inline double seconds_per_call(const std::function<double()>& f, double min_time) {
  using clock = std::chrono::steady_clock;
  volatile double sink = 0.0;
  std::size_t reps = 1;
  double best = 0.0;
  for (int trial = 0; trial < 5;) {
    const auto t0 = clock::now();
    for (std::size_t i = 0; i < reps; ++i) sink = sink + f();
    const double dt = std::chrono::duration<double>(clock::now() - t0).count();
    if (dt < min_time) {
      reps *= dt > 0.0 ? std::max<std::size_t>(2, static_cast<std::size_t>(1.5 * min_time / dt)) : 10;
      continue;
    }
    const double per_call = dt / static_cast<double>(reps);
    if (trial == 0 || per_call < best) best = per_call;
    ++trial;
  }
  return best;
}

class CsvWriter {
public:
  CsvWriter(const KnobOptions& opt, const std::string& knob, const std::vector<std::string>& comments)
      : path_(opt.out_dir / (knob + ".csv")) {
    std::filesystem::create_directories(opt.out_dir);
    os_.open(path_);
    require(static_cast<bool>(os_), "accuracy_cost: cannot write " + path_.string());
    for (const auto& c : comments) os_ << "# " << c << '\n';
    os_ << "method,knob_value,error,reference,wall_seconds,work_units\n";
  }
  void row(const std::string& method, double knob, double error, double reference, double seconds, double work) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s,%.6g,%.6e,%.12g,%.6e,%.6g\n", method.c_str(), knob, error, reference, seconds,
                  work);
    os_ << buf;
  }
  const std::filesystem::path& path() const { return path_; }

private:
  std::filesystem::path path_;
  std::ofstream os_;
};

/// Reference fall time tau(P) by Newton on tau - 1 + exp(-tau) = P in long double,
/// independent of the Lambert W code (tau + expm1(-tau) keeps the small-tau digits).
inline long double reference_fall_time(long double P) {
  if (P == 0.0L) return 0.0L;
  long double tau = P < 1e-3L ? std::sqrt(2.0L * P) * (1.0L + std::sqrt(2.0L * P) / 6.0L) : P + 1.0L;
  for (int i = 0; i < 200; ++i) {
    const long double f = tau + std::expm1(-tau) - P;
    const long double step = f / (-std::expm1(-tau));
    tau -= step;
    if (std::fabs(step) <= 1e-19L * tau) break;
  }
  return tau;
}

/// Knob 1: t0 by Lambert W0 (Eq. 7.8, E20) vs the Taylor form (Eq. 7.11) over P = k_s s0 / v_f.
inline std::filesystem::path sweep_stokes_t0(const KnobOptions& opt) {
  CsvWriter csv(opt, "stokes_t0",
                {"knob: Ch. 7 fall time t0, exact (Lambert W0, Eq. 7.8 / E20) vs Taylor (Eq. 7.11), over P = k_s s0 / v_f",
                 "error: |tau - tau_ref| / tau_ref, tau = k_s t0; reference: long-double Newton on Eq. 7.6",
                 "knob_value: P; work_units: calls"});
  const int per_decade = opt.quick ? 2 : 4;
  for (int i = -6 * per_decade; i <= 3 * per_decade; ++i) {
    const double P = std::pow(10.0, static_cast<double>(i) / per_decade);
    const double ref = static_cast<double>(reference_fall_time(P));
    double volatile Pv = P;
    const double exact = analytical::stokes_fall_time_exact(P), taylor = analytical::stokes_fall_time_taylor(P);
    const double t_exact = seconds_per_call([&] { return analytical::stokes_fall_time_exact(Pv); }, opt.min_time());
    const double t_taylor = seconds_per_call([&] { return analytical::stokes_fall_time_taylor(Pv); }, opt.min_time());
    csv.row("lambert_w0", P, std::abs(exact - ref) / ref, ref, t_exact, 1);
    csv.row("taylor", P, std::abs(taylor - ref) / ref, ref, t_taylor, 1);
  }
  return csv.path();
}

/// Knob 2: Eq. 6.24 by adaptive Gauss–Kronrod (relative tolerance sweep) vs Eq. 6.25, at the
/// arch of Table 6.1's first row.
inline std::filesystem::path sweep_arch_quadrature(const KnobOptions& opt) {
  CsvWriter csv(opt, "arch_q624",
                {"knob: Ch. 6 discharge, Eq. 6.24 adaptive Gauss-Kronrod (knob_value = relative tolerance) vs Eq. 6.25",
                 "case: Table 6.1 row 1 (d_p 2.27 mm, D 25 mm, n 0.35, phi_p 25.3 deg)",
                 "error: |Q - Q_ref| / Q_ref; reference: Eq. 6.24 at tolerance 1e-14; work_units: integrand evaluations"});
  analytical::FreeFallArchParams p;
  p.grain_diameter = units::length::from_value(2.27e-3);
  p.opening_width = units::length::from_value(25e-3);
  p.porosity = 0.35;
  p.friction_angle = 25.3 * units::deg;
  const auto a = analytical::free_fall_arch(p);
  const double R = a.R.value(), D0 = a.D0.value(), th = a.theta.value(), n = p.porosity, g = 9.81;
  const double ref = analytical::arch_detail::discharge_integral(R, D0, th, n, g, 1e-14).value;
  for (int e = 1; e <= 13; e += opt.quick ? 2 : 1) {
    const double tol = std::pow(10.0, -e);
    const auto q = analytical::arch_detail::discharge_integral(R, D0, th, n, g, tol);
    const double t = seconds_per_call([&] { return analytical::arch_detail::discharge_integral(R, D0, th, n, g, tol).value; },
                                      opt.min_time());
    csv.row("eq_6_24", tol, std::abs(q.value - ref) / ref, ref, t, static_cast<double>(q.evaluations));
  }
  double volatile s0 = a.s0.value();
  const double q625 = analytical::arch_detail::discharge_approx(s0, D0, n, g);
  const double t625 = seconds_per_call([&] { return analytical::arch_detail::discharge_approx(s0, D0, n, g); }, opt.min_time());
  csv.row("eq_6_25", 0, std::abs(q625 - ref) / ref, ref, t625, 1);
  return csv.path();
}

/// Knob 3: Nedderman–Tüzün series terms vs tolerance at y/D = 1 and 10 (plane and axisymmetric).
inline std::filesystem::path sweep_kinematic_series(const KnobOptions& opt) {
  CsvWriter csv(opt, "nt_series",
                {"knob: Nedderman-Tuzun series (Eq. 4.4, E9) tolerance; D 10 mm, W 100 mm, d_p 1.5 mm, x = 4 mm",
                 "error: |v - v_ref| / V_p; reference: the series at tol 1e-15; work_units: terms summed",
                 "method: <geometry>_y<y/D>D"});
  const double D = 0.01, W = 0.1;
  for (auto g : {analytical::BinGeometry::plane, analytical::BinGeometry::axisymmetric}) {
    const analytical::KinematicVelocityParams p{
        g, units::length::from_value(D), units::length::from_value(W), units::velocity::from_value(0.01),
        analytical::default_kinematic_constant(g, units::length::from_value(1.5e-3))};
    for (double yd : {1.0, 10.0}) {
      const auto x = units::length::from_value(0.004), y = units::length::from_value(yd * D);
      const double ref = analytical::kinematic_velocity(p, x, y, 1e-15).v.value();
      const std::string method = std::string(g == analytical::BinGeometry::plane ? "plane" : "axisymmetric") + "_y" +
                                 std::to_string(static_cast<int>(yd)) + "D";
      for (int e = 1; e <= 14; e += opt.quick ? 2 : 1) {
        const double tol = std::pow(10.0, -e);
        const auto r = analytical::kinematic_velocity(p, x, y, tol);
        const double t = seconds_per_call([&] { return analytical::kinematic_velocity(p, x, y, tol).v.value(); },
                                          opt.min_time());
        csv.row(method, tol, std::abs(r.v.value() - ref) / 0.01, ref, t, r.terms);
      }
    }
  }
  return csv.path();
}

/// Knob 4: Ch. 8 critical velocity, closed form (E24) vs Gauss–Legendre quadrature of Eqs.
/// 8.2–8.6 with N points (Table 8.1 base case, lambda = 0).
inline std::filesystem::path sweep_jet_quadrature(const KnobOptions& opt) {
  CsvWriter csv(opt, "jet_quadrature",
                {"knob: Ch. 8 V(lambda = 0), Gauss-Legendre quadrature of Eqs. 8.2-8.6 (knob_value = points) vs the closed form",
                 "case: Table 8.1 base (d_p 0.9 mm, d_in 0.62 mm, H0 0.3 m, n 0.35, phi 35 deg, theta 64 deg, phi_s 0.52)",
                 "error: |V - V_closed| / V_closed; reference: closed form (E24, its error row is 0 -> plotted at 1e-16)",
                 "work_units: integrand evaluations (4 integrals x N points)"});
  analytical::JetOnsetParams p;
  p.grain_diameter = units::length::from_value(0.9e-3);
  p.inlet_width = units::length::from_value(0.62e-3);
  p.bed_height = units::length::from_value(0.3);
  p.friction_angle = 35.0 * units::deg;
  const auto m = analytical::jet_detail::make_model(p);
  double volatile lambda = 0.0;
  const double ref = m.velocity_closed(0.0);
  const double t_closed = seconds_per_call([&] { return m.velocity_closed(lambda); }, opt.min_time());
  csv.row("closed_form", 0, 0.0, ref, t_closed, 1);
  for (int N = 1; N <= 4096; N *= 2) {
    const auto rule = analytical::quadrature::gauss_legendre_rule(N);
    const double v = m.velocity_quadrature(0.0, rule);
    const double t = seconds_per_call([&] { return m.velocity_quadrature(lambda, rule); }, opt.min_time());
    csv.row("gauss_legendre", N, std::abs(v - ref) / ref, ref, t, 4.0 * N);
  }
  return csv.path();
}

/// Runs every analytical sweep; returns the CSV paths.
inline std::vector<std::filesystem::path> run_analytical_knobs(const KnobOptions& opt) {
  return {sweep_stokes_t0(opt), sweep_arch_quadrature(opt), sweep_kinematic_series(opt), sweep_jet_quadrature(opt)};
}

}  // namespace sinkhole::accuracy_cost
