#pragma once
// The erosion angle (Fig. 5.10): the slope of the boundary between original and supplied grains.
// One definition for the scene runner (scene::erosion_angle_deg) and the validation harnesses.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "../core/constants.hpp"
#include "particles.hpp"

namespace sinkhole::dem {

/// In bins of width 2 d of the horizontal distance r = distance(x) from the defect over [0, reach),
/// the lowest supplied grain gives the boundary height z_b(r); a least-squares line z_b = a + b r
/// over the bins between the defect's elevation and two diameters below the top of the original
/// grains gives atan(|b|) in degrees. NaN when fewer than three bins qualify. The cut is below the
/// highest original grain, not below the packed surface: supplied grains lying on the untouched
/// original top (the flat rim of the crater) sit a grain or two below the packed surface once the
/// supply layer is on it, and counting them or not moved the angle of a guo-run4 bed between 43
/// and 64 deg for a millimetre of the cut (docs/validation.md).
template <int Dim, class Distance>
double erosion_angle_deg(const Particles<Dim>& p, const Distance& distance, double diameter, double reach,
                         double defect_elevation) {
  const double w = 2.0 * diameter;
  const std::size_t nb = static_cast<std::size_t>(std::max(1.0, std::ceil(reach / w)));
  std::vector<double> zmin(nb, INFINITY);
  double top = -INFINITY;  // the highest original grain
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.tag[i] != GrainTag::supplied) {
      top = std::max(top, p.position[i][Dim - 1]);
      continue;
    }
    const double r = distance(p.position[i]);
    if (std::isnan(r)) continue;
    const auto b = r > 0.0 ? static_cast<std::size_t>(std::min(r / w, static_cast<double>(nb))) : 0;  // in the opening: the first bin
    if (b < nb) zmin[b] = std::min(zmin[b], p.position[i][Dim - 1]);
  }
  double sr = 0, sz = 0, srr = 0, srz = 0;
  int m = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    const double z = zmin[b];
    if (!std::isfinite(z) || z > top - 2.0 * diameter || z < defect_elevation) continue;
    const double r = (static_cast<double>(b) + 0.5) * w;
    sr += r; sz += z; srr += r * r; srz += r * z;
    ++m;
  }
  if (m < 3) return NAN;
  const double den = m * srr - sr * sr;
  if (den <= 0.0) return NAN;
  const double slope = (m * srz - sr * sz) / den;
  return std::atan(std::abs(slope)) * 180.0 / constants::pi;
}

}  // namespace sinkhole::dem
