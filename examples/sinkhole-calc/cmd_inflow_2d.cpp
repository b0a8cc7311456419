// sinkhole-calc inflow-2d: water inflow per unit pipe length into a crown slot (Guo et al. 2013b):
// Eq. 2.1 exact (ERRATA E1) or Eq. 3.3 small opening (E2). Heights from the pipe centre (Ch. 3).
#include <sinkhole/analytical/inflow.hpp>

#include <cmath>
#include <memory>
#include <string>

#include "command.hpp"

namespace {
void setup_inflow_2d(sinkhole::calc::Subcommand& cmd) {
  namespace u = sinkhole::units;
  namespace a = sinkhole::analytical;
  auto* k = &cmd.quantity<u::hydraulic_conductivity>("--k", "permeability k", "velocity", "", "> 0");
  auto* r = &cmd.quantity<u::length>("--pipe-radius", "pipe radius r", "length", "", "> 0");
  auto* D = &cmd.quantity<u::length>("--defect", "slot width D (r' = D/(2 pi))", "length", "", "r' < h_s - r");
  auto* hs = &cmd.quantity<u::length>("--sand-height", "sand surface above the pipe centre h_s", "length", "", "> r");
  auto* hw = &cmd.quantity<u::length>("--water-level", "water surface above the pipe centre h_w", "length", "", ">= h_s");
  auto form = std::make_shared<std::string>("exact");
  cmd.app()
      .add_option("--form", *form, "exact (Eq. 2.1) or small-opening (Eq. 3.3)")
      ->check(CLI::IsMember({"exact", "small-opening"}))
      ->default_str("exact");
  cmd.run = [=](sinkhole::calc::Output& out) {
    const a::SlotInflow2D in{(*k)(), (*r)(), (*D)(), (*hs)(), (*hw)()};
    sinkhole::require(in.conductivity.value() > 0.0, "--k must be > 0");
    sinkhole::require(in.pipe_radius.value() > 0.0, "--pipe-radius must be > 0");
    sinkhole::require(in.defect_width.value() > 0.0, "--defect must be > 0");
    sinkhole::require(in.sand_height_above_pipe_centre > in.pipe_radius, "--sand-height must be > --pipe-radius (both from the pipe centre)");
    sinkhole::require(in.water_level_above_pipe_centre >= in.sand_height_above_pipe_centre,
                      "--water-level must be >= --sand-height (both from the pipe centre)");
    try {
      const auto q = *form == "exact" ? a::inflow_2d_exact(in) : a::inflow_2d_small_opening(in);
      sinkhole::require(std::isfinite(q.value()), "--k and the heights give a non-finite inflow");
      out.add("q_w", q.value(), "m^2/s");
    } catch (const sinkhole::Error& e) {
      throw sinkhole::Error(std::string(e.what()) + " [--defect, --sand-height, --pipe-radius]");
    }
  };
}
}  // namespace
SINKHOLE_CALC_COMMAND(inflow_2d, "inflow-2d",
                      "water inflow per unit length into a crown slot (Eq. 2.1 / 3.3; heights from the pipe centre)", setup_inflow_2d);
