#pragma once
// The incremental spring + Coulomb slider update shared by the linear (PFC) and the Mindlin
// tangential laws; see linear_tangential.hpp for the algorithm.
#include <cmath>

#include "kinematics.hpp"

namespace sinkhole::dem::detail {

// The force is -ks xi - c vt with xi the (slip-corrected) spring: the dashpot part -c vt goes to
// dashpot.tangential while sticking and dashpot.slip while sliding (with Track; System books its
// work), the spring part is elastic energy or Coulomb loss.
template <bool Track, int Dim>
SINKHOLE_DEM_INLINE Vec<Dim> spring_slider(const ContactKinematics<Dim>& k, double fn, Vec<Dim>& xi,
                              double dt, double ks, double c, double mu, EnergyTally& e,
                              DashpotForce<Dim>& dashpot) {
  // Rotate the stored displacement into the current tangent plane, keeping its length.
  const double old2 = xi.squaredNorm();
  xi -= xi.dot(k.n) * k.n;
  const double new2 = xi.squaredNorm();
  if (new2 > 0.0 && new2 != old2) xi *= std::sqrt(old2 / new2);
  xi += k.vt * dt;
  Vec<Dim> ft = -ks * xi - c * k.vt;
  const double fmax = mu * (fn > 0.0 ? fn : 0.0);
  const double ft2 = ft.squaredNorm();
  if (ft2 > fmax * fmax) {
    ft *= (ft2 > 0.0 ? fmax / std::sqrt(ft2) : 0.0);
    if constexpr (Track) {
      // Sliding: the work of the spring force over the slip (trapezoidal in time) minus the
      // change of the spring's stored energy is the Coulomb loss.
      const Vec<Dim> ds = k.vt * dt;
      const Vec<Dim> xi_old = xi - ds;
      const Vec<Dim> xi_new = -(ft + c * k.vt) / ks;
      e.dissipated_friction +=
          0.5 * ks * ((xi_old + xi_new).dot(ds) - xi_new.squaredNorm() + xi_old.squaredNorm());
      xi = xi_new;
      dashpot.slip = -c * k.vt;
    } else {
      xi = -(ft + c * k.vt) / ks;
    }
  } else if constexpr (Track) {
    dashpot.tangential = -c * k.vt;
  }
  // Sticking: the spring stores exactly its work.
  if constexpr (Track) e.elastic_tangential += 0.5 * ks * xi.squaredNorm();
  return ft;
}

}  // namespace sinkhole::dem::detail
