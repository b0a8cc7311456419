// silo_discharge: dry discharge of a flat-bottom silo through a slot (2D) or a circular orifice
// (3D) -- Beverloo's law, Eq. 2.17 = 5.8 (thesis Ch. 6, Table 6.1; DESIGN section 6).
//
//   silo_discharge --dim 3 --opening 7                 # one opening, D/d = 7
//   silo_discharge --dim 2 --opening 9 12 15 18 21     # a sweep from one packing + Beverloo fit
//
// Writes to --out (default results/silo-2d or results/silo-3d):
//   discharge_D<D/d>.csv   time_s, discharged_mass_kg, discharged_grains (one row per sample)
//   sweep.csv              per opening: the steady rate, the fitted and Beverloo's (C = 0.58, k = 1.5)
//   summary.json           setup, per opening the steady rate and its averaging window, the fit
//   grains_D<D/d>_<k>.vtp  grain snapshots (ParaView: Glyph filter, Sphere, scale by radius x 2)
// The scene and its physics: silo_scene.hpp. 2D disks carry sphere masses in a slab one grain
// diameter thick, so a 2D mass rate per unit slot length is the rate divided by d.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "silo_scene.hpp"
#include "sinkhole/analytical/beverloo.hpp"
#include "sinkhole/io/csv.hpp"
#include "sinkhole/io/vtk.hpp"

using namespace sinkhole;
using namespace sinkhole::silo;

namespace {

struct Options {
  int dim = 3;
  std::vector<double> openings;
  std::string out;
  double duration = 0.4;
  double width = 20.0;
  double height = 14.0;
  std::uint64_t seed = 1;
  int snapshots = 5;
};

std::string label(double opening) {
  std::ostringstream os;
  os << opening;
  return os.str();
}

/// Beverloo's rate for the silo's grains (2D: per unit slot length times the slab thickness d,
/// so it compares with the measured slab rate directly).
template <int Dim>
double beverloo_rate(double opening, const SiloSetup& s, double bulk_density, analytical::BeverlooConstants c) {
  const double n = 1.0 - bulk_density / s.density;  // 2D: the slab's equivalent porosity
  if (c.k * s.d >= opening) return 0.0;
  const auto W0 = units::length::from_value(opening);
  const auto dp = units::length::from_value(s.d);
  const auto rho_s = units::density::from_value(s.density);
  if constexpr (Dim == 3) return analytical::beverloo_orifice(W0, dp, rho_s, n, c).mass_rate.value();
  else return s.d * analytical::beverloo_slot(W0, dp, rho_s, n, c).mass_rate.value();
}

template <int Dim>
int run(const Options& o) {
  SiloSetup s;
  s.duration = o.duration;
  s.width = o.width;
  s.height = o.height;
  s.seed = o.seed;
  s.window_fraction = 0.35;  // the fill stays above ~D until the window closes (docs/silo.md)
  std::vector<double> openings = o.openings;
  if (openings.empty()) openings = {Dim == 3 ? 7.0 : 12.0};
  for (double D : openings) {
    s.opening = D;
    check_setup(s);
  }
  const std::string out = o.out.empty() ? (Dim == 3 ? "results/silo-3d" : "results/silo-2d") : o.out;
  std::filesystem::create_directories(out);
  std::cerr << "packing the " << Dim << "D silo (" << s.width << " d wide, " << s.height << " d high) ...\n";
  const SiloBed<Dim> bed = pack_silo<Dim>(s);
  std::cout << "silo " << Dim << "D: " << bed.system.size() << " grains of " << s.d * 1e3 << " mm, porosity "
            << bed.porosity << (Dim == 2 ? " (areal)" : "") << ", bulk density " << bed.bulk_density << " kg/m^3\n";

  std::vector<SiloResult> results;
  std::vector<double> fit_D, fit_W;
  for (double D : openings) {
    s.opening = D;
    const std::string tag = label(D);
    io::CsvWriter csv(out + "/discharge_D" + tag + ".csv", {"time_s", "discharged_mass_kg", "discharged_grains"});
    const double snap_every = o.snapshots > 0 ? s.duration / o.snapshots : 0.0;
    double next_snap = 0.0;
    int snap = 0;
    const SiloResult r = discharge_silo(bed, s, [&](const System<Dim>& sys, double m) {
      csv.row({sys.time(), m, static_cast<double>(sys.erosion_log().size())});
      if (o.snapshots > 0 && sys.time() + 1e-12 >= next_snap) {
        char name[64];
        std::snprintf(name, sizeof name, "/grains_D%s_%03d.vtp", tag.c_str(), snap++);
        io::write_grains_vtp(out + name, sys.particles(), sys.time());
        next_snap += snap_every;
      }
    });
    std::cout << "  D/d = " << D << ": " << r.discharged_grains << " grains out in " << r.end_time << " s, "
              << (!r.clogged && r.window_hi <= r.window_lo ? "no averaging window (the silo emptied too soon: make it larger), "
                  : !r.clogged && !r.steady                ? "intermittent, "
                                                           : "")
              << (r.clogged ? "clogged (no grain for " + std::to_string(s.clog_time) + " s)"
                            : "steady rate " + std::to_string(r.rate) + " kg/s over [" + std::to_string(r.window_lo) +
                                  ", " + std::to_string(r.window_hi) + "] s")
              << '\n';
    if (r.steady) {
      fit_D.push_back(D * s.d);
      fit_W.push_back(r.rate);
    }
    results.push_back(r);
  }

  const bool fitted = fit_D.size() >= 3;
  BeverlooFit fit;
  if (fitted) fit = fit_beverloo(fit_D, fit_W, s.d);
  // Beverloo's C from the fitted prefactor: C' = C rho_b sqrt(g) (3D), C rho_b sqrt(g) d (2D slab)
  const double C_fit = fitted ? fit.C / (bed.bulk_density * std::sqrt(constants::gravity) * (Dim == 2 ? s.d : 1.0)) : 0.0;
  const analytical::BeverlooConstants standard{};
  {
    io::CsvWriter sweep(out + "/sweep.csv", {"opening_over_d", "opening_m", "rate_kg_s", "fit_kg_s", "beverloo_kg_s", "clogged"});
    for (std::size_t k = 0; k < openings.size(); ++k) {
      const double D = openings[k] * s.d;
      const double f = fitted && D > fit.k * s.d ? fit.C * std::pow(D - fit.k * s.d, fit.beta) : NAN;
      sweep.row({openings[k], D, results[k].clogged ? NAN : results[k].rate, f,
                 beverloo_rate<Dim>(D, s, bed.bulk_density, standard), results[k].clogged ? 1.0 : 0.0});
    }
  }
  std::ofstream js(out + "/summary.json");
  js << std::setprecision(8);
  js << "{\n  \"dim\": " << Dim << ",\n  \"grains\": " << bed.system.size() << ",\n  \"grain_diameter_m\": " << s.d
     << ",\n  \"grain_density_kg_m3\": " << s.density << ",\n  \"porosity\": " << bed.porosity
     << ",\n  \"bulk_density_kg_m3\": " << bed.bulk_density << ",\n  \"silo_width_over_d\": " << s.width
     << ",\n  \"fill_height_over_d\": " << s.height << ",\n  \"stiffness_N_m\": " << s.kn << ",\n  \"friction\": " << s.mu
     << ",\n  \"seed\": " << s.seed << ",\n  \"runs\": [\n";
  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto& r = results[k];
    js << "    {\"opening_over_d\": " << openings[k] << ", \"opening_m\": " << openings[k] * s.d
       << ", \"clogged\": " << (r.clogged ? "true" : "false") << ", \"steady\": " << (r.steady ? "true" : "false") << ", \"discharged_grains\": " << r.discharged_grains
       << ", \"steady_rate_kg_s\": " << r.rate << ", \"rate_first_half_kg_s\": " << r.rate_first_half
       << ", \"rate_second_half_kg_s\": " << r.rate_second_half << ", \"window_s\": [" << r.window_lo << ", "
       << r.window_hi << "]";
    if (Dim == 2) js << ", \"steady_rate_per_width_kg_s_m\": " << r.rate / s.d;
    js << ", \"beverloo_kg_s\": " << beverloo_rate<Dim>(openings[k] * s.d, s, bed.bulk_density, standard) << "}"
       << (k + 1 < results.size() ? "," : "") << "\n";
  }
  js << "  ],\n  \"beverloo_reference\": {\"C\": " << standard.C << ", \"k\": " << standard.k << "}";
  if (fitted)
    js << ",\n  \"fit\": {\"exponent\": " << fit.beta << ", \"k\": " << fit.k << ", \"C\": " << C_fit
       << ", \"prefactor\": " << fit.C << ", \"rms_log_residual\": " << fit.rms << "}";
  js << "\n}\n";
  require(static_cast<bool>(js), "silo_discharge: writing " + out + "/summary.json failed");
  if (fitted)
    std::cout << "Beverloo fit W = C rho_b sqrt(g) (D - k d)^beta: beta = " << fit.beta << ", k = " << fit.k
              << ", C = " << C_fit << " (expected beta " << (Dim == 3 ? "2.5" : "1.5") << ")\n";
  std::cout << "wrote " << out << "/summary.json, sweep.csv, discharge_D*.csv, grains_D*.vtp\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  const CLI::Validator positive(
      [](std::string& text) {
        try {
          std::size_t used = 0;
          const double x = std::stod(text, &used);
          if (used == text.size() && std::isfinite(x) && x > 0.0) return std::string();
        } catch (const std::exception&) {
        }
        return "must be a positive number, got '" + text + "'";
      },
      "POSITIVE");
  CLI::App app{"silo_discharge: dry discharge of a flat-bottom silo through a floor slot (2D) or a circular "
               "orifice (3D), steady rate and Beverloo fit"};
  app.add_option("--dim", o.dim, "2 (disks, slot) or 3 (spheres, orifice)")->check(CLI::IsMember({2, 3}));
  app.add_option("--opening", o.openings, "opening width D / d (one or more; default 7 in 3D, 12 in 2D)")
      ->check(positive);
  app.add_option("--out", o.out, "output directory (default results/silo-2d or results/silo-3d)");
  app.add_option("--duration", o.duration, "seconds of discharge per opening (default 0.4)")->check(positive);
  app.add_option("--width", o.width, "silo width / d (default 20)")->check(positive);
  app.add_option("--height", o.height, "fill height / d (default 14)")->check(positive);
  app.add_option("--seed", o.seed, "packing seed (default 1)");
  app.add_option("--snapshots", o.snapshots, "VTK snapshots per opening (default 5; 0 = none)")->check(CLI::NonNegativeNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "silo_discharge: " << e.what() << '\n';
    return 2;
  }
  try {
    return o.dim == 2 ? run<2>(o) : run<3>(o);
  } catch (const sinkhole::Error& e) {
    std::cerr << "silo_discharge: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "silo_discharge: internal error: " << e.what() << '\n';
    return 3;
  }
}
