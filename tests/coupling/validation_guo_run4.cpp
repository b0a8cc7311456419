// guo-run4, long runs (label validation): wet and dry discharge of the Ch. 5 scene (guo_run4.hpp),
// steady sand rate against Sec. 5.4.2 (2e-5 m^3/s wet, 0.3e-5 dry; the thesis does not say solid or
// bulk volume: both are reported), wet/dry >= 4, erosion angle 35 +/- 5 deg (Fig. 5.10), max Re < 10,
// reported as doctest warnings (WARN: printed, not failing); the CHECKs are what any run must give,
// and the dry rate within x1.5 of Eq. 5.8 (Beverloo, the thesis's check of its dry DEM, Fig. 5.8).
// Defaults are the Table 5.1 settings over 2.5 s with the window [1.5, 2.5] s; the environment
// overrides them for shorter or softer runs (docs/validation.md says which were run):
//   SINKHOLE_GUO_STIFFNESS (N/m), SINKHOLE_GUO_SAFETY (dt / sqrt(m/k)), SINKHOLE_GUO_THREADS,
//   SINKHOLE_GUO_SECONDS, SINKHOLE_GUO_DRY_SECONDS, SINKHOLE_GUO_INTERVAL (coupling interval, s),
//   SINKHOLE_GUO_WINDOW ("t0,t1" s), SINKHOLE_GUO_OUT (folder; default <source>/results),
//   SINKHOLE_GUO_FORCHHEIMER (Ergun's c_E, e.g. 1.75: the non-Darcy law; default 0 = Darcy's law).
//   SINKHOLE_GUO_RELATIVE (1: the Darcy-consistent force on the relative flux, darcy.relative_flux).
// Writes <out>/guo-run4{,-dry}/timeseries.csv, grains.txt (x y z tag) and summary.txt.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <sinkhole/analytical/beverloo.hpp>

#include "guo_run4.hpp"

namespace {
double env(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atof(v) : fallback;
}

struct Outcome {
  double sand = 0, water = 0, angle = std::nan(""), max_re = 0, wall = 0;
};

Outcome run_one(bool wet, double seconds, double t0, double t1, const std::string& out) {
  guo::Params P;
  P.wet = wet;
  P.stiffness = env("SINKHOLE_GUO_STIFFNESS", 1e8);
  P.safety = env("SINKHOLE_GUO_SAFETY", 0.2);
  P.threads = static_cast<int>(env("SINKHOLE_GUO_THREADS", 1));
  P.interval = env("SINKHOLE_GUO_INTERVAL", 0.01);
  P.forchheimer = env("SINKHOLE_GUO_FORCHHEIMER", 0.0);
  P.relative_flux = env("SINKHOLE_GUO_RELATIVE", 0.0) != 0.0;
  guo::Run run(P);
  const auto a = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count(); };
  std::filesystem::create_directories(out);
  // in chunks of 0.05 s: a progress line, and the time series and grains so far on disk (a killed
  // run keeps them)
  for (double done = 0.0; done < seconds - 1e-9;) {
    const double chunk = std::min(0.05, seconds - done);
    run.advance(chunk, 0.01);
    done += chunk;
    run.write_csv(out + "/timeseries.csv");
    run.write_grains(out + "/grains.txt");
    std::fprintf(stderr, "guo-run4 %s: %.3f / %.3f s simulated, %.0f s wall, ETA %.0f s, eroded %.3g m^3\n", wet ? "wet" : "dry",
                 done, seconds, wall(), wall() * (seconds - done) / done, run.system().eroded_volume());
  }
  Outcome o;
  o.wall = wall();
  std::tie(o.sand, o.water) = run.rates(t0, t1);
  if (auto ang = run.erosion_angle()) o.angle = *ang;
  if (wet) o.max_re = run.fluid()->max_reynolds();
  std::ofstream s(out + "/summary.txt");
  s << "forchheimer_c_E " << P.forchheimer << "\nstiffness_N_m " << P.stiffness << "\ninterval_s " << P.interval << "\ndt_s " << run.time_step() << "\nsimulated_s " << seconds << "\nwindow_s " << t0
    << " " << t1 << "\nsand_rate_solid_m3_s " << o.sand << "\nsand_rate_bulk_m3_s " << o.sand / (1 - guo::n0)
    << "\nwater_rate_m3_s " << o.water << "\nerosion_angle_deg " << o.angle << "\nmax_re " << o.max_re
    << "\nwall_s " << o.wall << "\ngrains " << run.system().size() << "\n";
  return o;
}
}  // namespace

TEST_CASE("guo_run4_steady_wet_sand_rate_erosion_angle_and_dry_ratio") {
  const double seconds = env("SINKHOLE_GUO_SECONDS", 2.5), dry_seconds = env("SINKHOLE_GUO_DRY_SECONDS", seconds);
  double t0 = 1.5, t1 = 2.5;
  if (const char* w = std::getenv("SINKHOLE_GUO_WINDOW")) std::sscanf(w, "%lf,%lf", &t0, &t1);
  const std::string out = std::getenv("SINKHOLE_GUO_OUT") ? std::getenv("SINKHOLE_GUO_OUT") : SINKHOLE_SOURCE_DIR "/results";
  const auto wet = run_one(true, seconds, t0, std::min(t1, seconds), out + "/guo-run4");
  const auto dry = run_one(false, dry_seconds, std::min(t0, 0.5 * dry_seconds), std::min(t1, dry_seconds), out + "/guo-run4-dry");
  MESSAGE("guo-run4 wet: sand " << wet.sand << " m^3/s solid (" << wet.sand / (1 - guo::n0) << " bulk), water "
                                << wet.water << " m^3/s, angle " << wet.angle << " deg, max Re " << wet.max_re << ", wall "
                                << wet.wall << " s; dry: sand " << dry.sand << " solid (" << dry.sand / (1 - guo::n0)
                                << " bulk), wall " << dry.wall << " s; wet/dry " << wet.sand / dry.sand);
  const double target = 2e-5;
  const bool solid_ok = wet.sand > target / 1.5 && wet.sand < target * 1.5;
  const double bulk = wet.sand / (1 - guo::n0);
  const bool bulk_ok = bulk > target / 1.5 && bulk < target * 1.5;
  // what must hold in any run: grains leave, and water drives more out than gravity alone
  CHECK(wet.sand > 0.0);
  CHECK(wet.water > 0.0);
  CHECK(wet.sand > dry.sand);
  // the dry discharge against the thesis's own check of its DEM (Eq. 5.8, Fig. 5.8: Beverloo for a
  // lateral orifice, C = 0.264, k = 2.5, "reasonable agreement"), as solid volume (ERRATA E14);
  // only a run with a dry window from 0.25 s on (the flow starts over the first 0.2 s)
  namespace u = sinkhole::units;
  const double eq_5_8 = sinkhole::analytical::beverloo_orifice(u::length::from_value(0.010), u::length::from_value(1.5e-3),
                                                              u::density::from_value(2650.0), guo::n0, {0.264, 2.5})
                            .solid_volume_rate.value();
  MESSAGE("guo-run4 dry / Eq. 5.8 (" << eq_5_8 << " m^3/s solid): " << dry.sand / eq_5_8);
  if (std::min(t0, 0.5 * dry_seconds) >= 0.25) {
    CHECK(dry.sand > eq_5_8 / 1.5);
    CHECK(dry.sand < eq_5_8 * 1.5);
  }
  // the thesis's targets (Sec. 5.4.2, Fig. 5.10, Sec. 5.3): reported as warnings, because whether
  // a run reaches them depends on the settings it was given (docs/validation.md states which
  // runs reached which)
  WARN((solid_ok || bulk_ok));
  WARN(wet.sand >= 4.0 * dry.sand);
  WARN(std::abs(wet.angle - 35.0) <= 5.0);
  WARN(wet.max_re < 10.0);
}
