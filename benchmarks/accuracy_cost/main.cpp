// accuracy_cost [--quick] [--out DIR]: measured error-versus-time sweeps of the solver knobs
// (issue 7). For now the analytical knobs (analytical_knobs.hpp); the DEM, Darcy and coupling
// knobs join here as they land. One CSV per knob under DIR (default results/accuracy_cost);
// scripts/plot-accuracy-cost turns them into docs/figures/accuracy_*.png.
#include <chrono>
#include <cstring>
#include <iostream>
#include <string>

#include "analytical_knobs.hpp"

int main(int argc, char** argv) {
  sinkhole::accuracy_cost::KnobOptions opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") opt.quick = true;
    else if (a == "--out" && i + 1 < argc) opt.out_dir = argv[++i];
    else if (a == "--help" || a == "-h") {
      std::cout << "usage: accuracy_cost [--quick] [--out DIR]\n"
                   "  writes one CSV per knob (method, knob_value, error, reference, wall_seconds, work_units)\n"
                   "  under DIR (default results/accuracy_cost); --quick: fewer points, shorter timing\n";
      return 0;
    } else {
      std::cerr << "accuracy_cost: unknown argument '" << a << "' (try --help)\n";
      return 2;
    }
  }
  try {
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& p : sinkhole::accuracy_cost::run_analytical_knobs(opt)) std::cout << "wrote " << p.string() << '\n';
    std::cout << "analytical knobs: "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
  } catch (const std::exception& e) {
    std::cerr << "accuracy_cost: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
