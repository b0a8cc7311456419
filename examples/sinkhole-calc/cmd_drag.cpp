// sinkhole-calc drag: drag force on one grain from a closure (Eqs. 2.7–2.16, 5.3–5.6; E10–E13).
#include <sinkhole/analytical/drag.hpp>

#include "command.hpp"

namespace {
void setup_drag(sinkhole::calc::Subcommand& cmd) {
  namespace u = sinkhole::units;
  namespace drag = sinkhole::analytical::drag;
  auto closure = std::make_shared<std::string>();
  cmd.app()
      .add_option("--closure", *closure, "stokes (2.7), white (2.8-2.9), ergun-wenyu (5.3-5.6), gidaspow, difelice (2.14-2.16)")
      ->check(CLI::IsMember({"stokes", "white", "ergun-wenyu", "gidaspow", "difelice"}))
      ->required();
  auto* dp = &cmd.quantity<u::length>("--dp", "grain diameter d_p", "length", "", "> 0");
  double* n = &cmd.number("--porosity", "porosity n", std::nullopt, "(0, 1)");
  auto* ur = &cmd.quantity<u::velocity>("--relative-velocity", "interstitial relative velocity u_f - u_p", "velocity", "",
                                        "finite; white: Re < 2e5");
  auto* rho_f = &cmd.quantity<u::density>("--rho-f", "water density", "density", "1000 kg/m^3", "> 0");
  auto* mu = &cmd.quantity<u::dynamic_viscosity>("--mu", "water viscosity", "viscosity", "1e-3 Pa s", "> 0");
  cmd.run = [=](sinkhole::calc::Output& out) {
    sinkhole::require((*dp)().value() > 0.0, "--dp must be > 0");
    sinkhole::require(*n > 0.0 && *n < 1.0, "--porosity must be in (0, 1)");
    sinkhole::require((*rho_f)().value() > 0.0, "--rho-f must be > 0");
    sinkhole::require((*mu)().value() > 0.0, "--mu must be > 0");
    drag::Closure c = drag::Closure::stokes;
    for (auto k : {drag::Closure::stokes, drag::Closure::white, drag::Closure::ergun_wen_yu, drag::Closure::gidaspow,
                   drag::Closure::di_felice})
      if (*closure == drag::name(k)) c = k;
    const double re = (*rho_f)().value() * std::abs((*ur)().value()) * (*dp)().value() / (*mu)().value();
    sinkhole::require(c != drag::Closure::white || re < 2e5,
                      "--relative-velocity too large for White's C_d (Eq. 2.9 needs Re < 2e5)");
    out.add("force", drag::checked_force(c, (*dp)().value(), *n, (*ur)().value(), (*rho_f)().value(), (*mu)().value()), "N");
  };
}
}  // namespace
SINKHOLE_CALC_COMMAND(drag, "drag", "drag force on one grain for a closure (interstitial relative velocity)", setup_drag);
