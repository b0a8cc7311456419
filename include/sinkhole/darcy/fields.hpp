#pragma once
// Fields<Dim>: the cell fields of the Darcy grid as structure-of-arrays SI doubles.
//   head          total head phi = p / gamma_w + elevation (m)           (Eq. 5.1)
//   conductivity  hydraulic conductivity per axis k_a (m/s), anisotropic (k_x, k_y[, k_z];
//                 Polar: k_r, k_theta; Axisymmetric: k_r, k_z)
//   porosity      n (-)
//   source        volumetric source Q-bar per unit volume (1/s)          (Eq. 5.1, B.1)
#include <array>
#include <cstddef>
#include <vector>

namespace sinkhole::darcy {

template <int Dim>
struct Fields {
  std::vector<double> head;
  std::array<std::vector<double>, Dim> conductivity;
  std::vector<double> porosity;
  std::vector<double> source;

  Fields() = default;
  explicit Fields(std::size_t cells, double k = 1e-3, double n = 0.4) { resize(cells, k, n); }
  void resize(std::size_t cells, double k = 1e-3, double n = 0.4) {
    head.assign(cells, 0.0);
    for (auto& ka : conductivity) ka.assign(cells, k);
    porosity.assign(cells, n);
    source.assign(cells, 0.0);
  }
  std::size_t size() const { return head.size(); }
};

}  // namespace sinkhole::darcy
