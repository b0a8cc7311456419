// sinkhole-calc inflow-3d: water inflow into a square crown orifice, Eq. 4.5-4.6 as printed
// (ERRATA E7: about 3-4x below the Ch. 4 measurements). Sand height from the pipe centre, water
// layer above the sand.
#include <sinkhole/analytical/inflow.hpp>

#include <cmath>
#include <string>

#include "command.hpp"

namespace {
void setup_inflow_3d(sinkhole::calc::Subcommand& cmd) {
  namespace u = sinkhole::units;
  namespace a = sinkhole::analytical;
  auto* k = &cmd.quantity<u::hydraulic_conductivity>("--k", "permeability k", "velocity", "", "> 0");
  auto* r = &cmd.quantity<u::length>("--pipe-radius", "pipe radius r_pipe", "length", "", "> 0");
  auto* D = &cmd.quantity<u::length>("--defect", "side D of the square orifice (r = sqrt(2/pi) D)", "length", "",
                                     "r <= h_s - r_pipe");
  auto* hs = &cmd.quantity<u::length>("--sand-height", "sand surface above the pipe centre h_s", "length", "", "> r_pipe");
  auto* layer = &cmd.quantity<u::length>("--water-layer", "free water above the sand surface h_w", "length", "", ">= 0");
  cmd.run = [=](sinkhole::calc::Output& out) {
    const a::OrificeInflow3D in{(*k)(), (*r)(), (*D)(), (*hs)(), (*layer)()};
    sinkhole::require(in.conductivity.value() > 0.0, "--k must be > 0");
    sinkhole::require(in.pipe_radius.value() > 0.0, "--pipe-radius must be > 0");
    sinkhole::require(in.defect_size.value() > 0.0, "--defect must be > 0");
    sinkhole::require(in.sand_height_above_pipe_centre > in.pipe_radius, "--sand-height must be > --pipe-radius (from the pipe centre)");
    sinkhole::require(in.water_layer_above_sand.value() >= 0.0, "--water-layer must be >= 0");
    try {
      const double Q = a::inflow_3d(in).value();
      sinkhole::require(std::isfinite(Q), "--k and the heights give a non-finite inflow");
      out.add("Q_w", Q, "m^3/s");
    } catch (const sinkhole::Error& e) {
      throw sinkhole::Error(std::string(e.what()) + " [--defect, --sand-height, --pipe-radius]");
    }
  };
}
}  // namespace
SINKHOLE_CALC_COMMAND(inflow_3d, "inflow-3d",
                      "water inflow into a crown orifice (Eq. 4.5-4.6 as printed; sand height from the pipe centre, "
                      "water layer above the sand)",
                      setup_inflow_3d);
