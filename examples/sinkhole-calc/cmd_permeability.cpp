// sinkhole-calc permeability: Kozeny–Carman hydraulic conductivity (Eq. 3.4 = 7.14, ERRATA E4).
#include <sinkhole/analytical/permeability.hpp>

#include <cmath>

#include "command.hpp"

namespace {
void setup_permeability(sinkhole::calc::Subcommand& cmd) {
  namespace u = sinkhole::units;
  auto* dp = &cmd.quantity<u::length>("--dp", "mean grain diameter d_p", "length", "", "> 0");
  double* n = &cmd.number("--porosity", "porosity n", std::nullopt, "(0, 1)");
  auto* gamma = &cmd.quantity<u::unit_weight>("--gamma-w", "unit weight of water gamma_w (Eq. 3.4 prints 10 kN/m^3)",
                                              "force/volume", "9810 N/m^3", "> 0");
  cmd.run = [=](sinkhole::calc::Output& out) {
    sinkhole::require(*n > 0.0 && *n < 1.0, "--porosity must be in (0, 1)");
    sinkhole::require((*dp)().value() > 0.0, "--dp must be > 0");
    sinkhole::require((*gamma)().value() > 0.0, "--gamma-w must be > 0");
    const double k = sinkhole::analytical::kozeny_carman((*dp)(), *n, (*gamma)()).value();
    sinkhole::require(std::isfinite(k), "--dp and --gamma-w give a non-finite permeability");
    out.add("k", k, "m/s");
  };
}
}  // namespace
SINKHOLE_CALC_COMMAND(permeability, "permeability",
                      "Kozeny-Carman permeability k of a sand (Eq. 3.4 = 7.14; gamma_w defaults to rho_f g)", setup_permeability);
