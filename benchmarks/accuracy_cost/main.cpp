// accuracy_cost [--quick] [--only GROUPS] [--out DIR]: measured error-versus-cost sweeps of the
// solver knobs (issue 7): analytical (analytical_knobs.hpp), Darcy (darcy_knobs.hpp), DEM
// (dem_knobs.hpp) and coupled DEM–Darcy (coupled_knobs.hpp). One CSV per knob under DIR (default
// results/accuracy_cost); scripts/plot-accuracy-cost turns them into docs/figures/accuracy_*.png.
// The DEM and coupled rows share one settled bed (reference_bed.hpp), made once per run.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <set>
#include <sstream>
#include <string>

#include "analytical_knobs.hpp"
#include "coupled_knobs.hpp"
#include "darcy_knobs.hpp"
#include "dem_knobs.hpp"
#include "dimension_knobs.hpp"
#include "guo_knobs.hpp"

int main(int argc, char** argv) {
  namespace ac = sinkhole::accuracy_cost;
  ac::KnobOptions opt;
  // Groups: a name selects all its knobs ("dem"), a dashed name one knob ("dem-skin").
  const std::set<std::string> all{"analytical", "darcy", "darcy-forchheimer", "dem", "dem-dt", "dem-stiffness", "dem-skin", "coupled",
                                  "presets", "coupled-interval", "coupled-porosity", "coupled-tolerance",
                                  "coupled-grain-size", "guo", "guo-stiffness", "guo-dt", "guo-interval",
                                  "guo-porosity", "guo-radius", "guo-tolerance", "guo-ensemble", "dimension"};
  std::set<std::string> only{"analytical", "darcy", "dem", "coupled"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") opt.quick = true;
    else if (a == "--out" && i + 1 < argc) opt.out_dir = argv[++i];
    else if (a == "--threads" && i + 1 < argc) opt.threads = std::max(1, std::atoi(argv[++i]));
    else if (a == "--guo-window" && i + 1 < argc) opt.guo_window = std::atof(argv[++i]);
    else if (a == "--only" && i + 1 < argc) {
      only.clear();
      std::stringstream ss(argv[++i]);
      for (std::string g; std::getline(ss, g, ',');) {
        if (!all.count(g)) {
          std::cerr << "accuracy_cost: unknown group '" << g << "' in --only (";
          for (const auto& n : all) std::cerr << (n == *all.begin() ? "" : ", ") << n;
          std::cerr << ")\n";
          return 2;
        }
        only.insert(g);
      }
    } else if (a == "--help" || a == "-h") {
      std::cout << "usage: accuracy_cost [--quick] [--only GROUP,...] [--out DIR] [--threads N] [--guo-window T]\n"
                   "  groups: analytical, darcy (darcy-forchheimer), dem (dem-dt, dem-stiffness, dem-skin),\n"
                   "          coupled (presets, coupled-interval, coupled-porosity, coupled-tolerance,\n"
                   "          coupled-grain-size), guo (opt-in: guo-stiffness, guo-dt, guo-interval, guo-porosity,\n"
                   "          guo-radius, guo-tolerance, guo-ensemble: guo-run4's stiffness, step, coupling-interval,\n"
                   "          porosity-map x cell, measurement-radius, solver-tolerance and chaos-ensemble rows,\n"
                   "          each 10-70 min of one core; --threads N,\n"
                   "          --guo-window T seconds, default 0.05), dimension (opt-in: Run 2D-14_T as disks vs\n"
                   "          its 3D slice, about 8 min on two threads)\n"
                   "  writes one CSV per knob (method, knob_value, error, reference, wall_seconds, work_units)\n"
                   "  under DIR (default results/accuracy_cost); --quick: fewer points, shorter timing and window\n";
      return 0;
    } else {
      std::cerr << "accuracy_cost: unknown argument '" << a << "' (try --help)\n";
      return 2;
    }
  }
  auto selected = [&](const std::string& name) {
    return only.count(name) > 0 || (name.find('-') != std::string::npos && only.count(name.substr(0, name.find('-'))) > 0) ||
           (name == "presets" && only.count("coupled") > 0);
  };
  auto group = [&](const char* name, const std::function<std::vector<std::filesystem::path>()>& run) {
    if (!selected(name)) return;
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& p : run()) std::cout << "wrote " << p.string() << '\n';
    std::cout << name << ": " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
              << " s\n" << std::flush;
  };
  try {
    group("analytical", [&] { return ac::run_analytical_knobs(opt); });
    group("darcy", [&] { return ac::run_darcy_knobs(opt); });
    group("darcy-forchheimer", [&] { return std::vector<std::filesystem::path>{ac::darcy_knobs::sweep_forchheimer(opt)}; });
    group("guo-stiffness", [&] { return std::vector<std::filesystem::path>{ac::sweep_guo_stiffness(opt)}; });
    group("guo-dt", [&] { return std::vector<std::filesystem::path>{ac::sweep_guo_time_step(opt)}; });
    group("guo-interval", [&] { return std::vector<std::filesystem::path>{ac::sweep_guo_interval(opt)}; });
    group("guo-porosity", [&] { return ac::sweep_guo_porosity(opt); });
    group("guo-radius", [&] { return std::vector<std::filesystem::path>{ac::sweep_guo_measurement_radius(opt)}; });
    group("guo-tolerance", [&] { return std::vector<std::filesystem::path>{ac::sweep_guo_tolerance(opt)}; });
    group("guo-ensemble", [&] { return std::vector<std::filesystem::path>{ac::sweep_guo_ensemble(opt)}; });
    group("dimension", [&] { return std::vector<std::filesystem::path>{ac::sweep_dimension(opt)}; });
    const char* bed_groups[] = {"dem-dt", "dem-stiffness", "dem-skin", "presets", "coupled-interval", "coupled-porosity",
                                "coupled-tolerance", "coupled-grain-size"};
    if (std::any_of(std::begin(bed_groups), std::end(bed_groups), selected)) {
      const auto t0 = std::chrono::steady_clock::now();
      const ac::BedStudy study(opt.quick);  // the one shared settled state
      std::cout << "shared settled bed: " << study.start.size() << " grains in "
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n" << std::flush;
      using paths = std::vector<std::filesystem::path>;
      group("dem-dt", [&] { return ac::sweep_dem_time_step(opt, study); });
      group("dem-stiffness", [&] { return paths{ac::sweep_dem_stiffness(opt, study)}; });
      group("dem-skin", [&] { return paths{ac::sweep_dem_skin(opt, study)}; });
      group("presets", [&] { return paths{ac::measure_presets(opt, study)}; });
      group("coupled-interval", [&] { return paths{ac::sweep_coupling_interval(opt, study)}; });
      group("coupled-porosity", [&] { return ac::sweep_porosity_map(opt, study); });
      group("coupled-tolerance", [&] { return paths{ac::sweep_darcy_tolerance(opt, study)}; });
      group("coupled-grain-size", [&] { return paths{ac::sweep_grain_size(opt, study)}; });
    }
  } catch (const std::exception& e) {
    std::cerr << "accuracy_cost: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
