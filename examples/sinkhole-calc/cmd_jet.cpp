// sinkhole-calc jet: critical velocity of an upward jet fluidising a sand bed (Ch. 8, E23–E26).
#include <sinkhole/analytical/jet_onset.hpp>

#include "command.hpp"

namespace {
void setup_jet(sinkhole::calc::Subcommand& cmd) {
  namespace u = sinkhole::units;
  namespace a = sinkhole::analytical;
  auto* dp = &cmd.quantity<u::length>("--dp", "grain diameter d_p", "length", "", "> 0");
  auto* din = &cmd.quantity<u::length>("--inlet", "inlet (slot) width d_in", "length", "", "> 0");
  auto* H0 = &cmd.quantity<u::length>("--bed-height", "sand bed height H0", "length", "", "> 0");
  double* n = &cmd.number("--porosity", "porosity n", std::nullopt, "(0, 1)");
  auto* phi = &cmd.quantity<u::angle>("--friction-angle", "internal friction angle phi", "angle", "", "(0, 90) deg");
  auto* theta = &cmd.quantity<u::angle>("--wedge-angle", "wedge angle theta (Alsaydalani and Clayton: 64 deg)", "angle",
                                        "64 deg", "(0, 90) deg");
  double* phis = &cmd.number("--sphericity", "grain sphericity phi_s", 0.52, "(0, 1]");
  auto* rho_s = &cmd.quantity<u::density>("--density", "grain density rho_s", "density", "", "> rho_f");
  auto* rho_f = &cmd.quantity<u::density>("--rho-f", "water density", "density", "1000 kg/m^3", "> 0");
  auto* mu = &cmd.quantity<u::dynamic_viscosity>("--mu", "water viscosity", "viscosity", "1e-3 Pa s", "> 0");
  auto* g = &cmd.quantity<u::acceleration>("--g", "gravitational acceleration", "acceleration", "9.81 m/s^2", "> 0");
  cmd.run = [=](sinkhole::calc::Output& out) {
    const double half_pi = 0.5 * sinkhole::constants::pi;
    sinkhole::require((*dp)().value() > 0.0, "--dp must be > 0");
    sinkhole::require((*din)().value() > 0.0, "--inlet must be > 0");
    sinkhole::require((*H0)().value() > 0.0, "--bed-height must be > 0");
    sinkhole::require(*n > 0.0 && *n < 1.0, "--porosity must be in (0, 1)");
    sinkhole::require((*phi)().value() > 0.0 && (*phi)().value() < half_pi, "--friction-angle must be in (0, 90) deg");
    sinkhole::require((*theta)().value() > 0.0 && (*theta)().value() < half_pi, "--wedge-angle must be in (0, 90) deg");
    sinkhole::require(*phis > 0.0 && *phis <= 1.0, "--sphericity must be in (0, 1]");
    sinkhole::require((*rho_f)().value() > 0.0, "--rho-f must be > 0");
    sinkhole::require((*rho_s)().value() > (*rho_f)().value(), "--density must exceed --rho-f");
    sinkhole::require((*mu)().value() > 0.0, "--mu must be > 0");
    sinkhole::require((*g)().value() > 0.0, "--g must be > 0");
    a::JetOnsetParams p;
    p.grain_diameter = (*dp)();
    p.inlet_width = (*din)();
    p.bed_height = (*H0)();
    p.porosity = *n;
    p.friction_angle = (*phi)();
    p.wedge_angle = (*theta)();
    p.sphericity = *phis;
    p.grain_density = (*rho_s)();
    p.fluid_density = (*rho_f)();
    p.viscosity = (*mu)();
    p.gravity = (*g)();
    const auto r = a::jet_onset(p);
    out.add("v_c", r.critical_velocity.value(), "m/s");
    out.add("lambda_c", r.lambda_c, "1");
    out.add("re_c", r.reynolds, "1");
    out.add("froude", r.froude, "1");
  };
}
}  // namespace
SINKHOLE_CALC_COMMAND(jet, "jet",
                      "critical upward-jet velocity that fluidises a sand bed, Re_c and densimetric Froude (Ch. 8, E23-E26)",
                      setup_jet);
