#pragma once
// Viscous (dashpot) damping of a contact, scaled by the pair's effective mass as LAMMPS
// gran/hooke/history and LIGGGHTS do. Two ways to set it:
//  - a damping rate gamma (1/s): dashpot coefficient c = gamma * m_eff (LAMMPS gamma_n);
//  - a coefficient of restitution e of a linear spring k: c = 2 zeta sqrt(k m_eff) with
//    zeta = -ln(e) / sqrt(pi^2 + ln(e)^2), so that a normal impact rebounds with e exactly
//    (spring-dashpot solution; the peers' gamma = 2.81605e6 1/s with k = 1e8 N/m and 1.5 mm
//    grains of 2650 kg/m^3 is e = 0.5).
#include <cmath>
#include <string>

#include "../../core/constants.hpp"
#include "../../core/error.hpp"

namespace sinkhole::dem {

class ViscousDamping {
public:
  enum class Mode { none, rate, restitution };

  ViscousDamping() = default;
  static ViscousDamping none() { return {}; }
  /// c = gamma * m_eff, gamma in 1/s.
  static ViscousDamping rate(double gamma) {
    require(std::isfinite(gamma) && gamma >= 0.0,
            "ViscousDamping::rate: damping rate must be >= 0 (1/s), got " + std::to_string(gamma));
    ViscousDamping d;
    d.mode_ = gamma > 0.0 ? Mode::rate : Mode::none;
    d.value_ = gamma;
    return d;
  }
  /// Coefficient of restitution e in (0, 1].
  static ViscousDamping restitution(double e) {
    require(std::isfinite(e) && e > 0.0 && e <= 1.0,
            "ViscousDamping::restitution: coefficient of restitution must be in (0, 1], got " +
                std::to_string(e));
    ViscousDamping d;
    d.mode_ = e < 1.0 ? Mode::restitution : Mode::none;
    d.value_ = e;
    const double l = std::log(e);
    d.zeta_ = -l / std::sqrt(constants::pi * constants::pi + l * l);
    return d;
  }

  Mode mode() const { return mode_; }
  bool active() const { return mode_ != Mode::none; }
  double value() const { return value_; }
  /// Damping ratio zeta (restitution mode).
  double zeta() const { return zeta_; }

  /// Dashpot coefficient (N s/m) for a contact of stiffness k and effective mass m_eff.
  double coefficient(double k, double m_eff) const {
    switch (mode_) {
      case Mode::rate: return value_ * m_eff;
      case Mode::restitution: return 2.0 * zeta_ * std::sqrt(k * m_eff);
      default: return 0.0;
    }
  }

private:
  Mode mode_ = Mode::none;
  double value_ = 0.0;
  double zeta_ = 0.0;
};

/// Damping rate gamma (1/s) that gives restitution e for a linear spring k and effective mass
/// m_eff: gamma = 2 zeta sqrt(k / m_eff).
inline double damping_rate_for_restitution(double e, double k, double m_eff) {
  return ViscousDamping::restitution(e).coefficient(k, m_eff) / m_eff;
}

/// Coefficient of restitution of a linear spring-dashpot contact with c = gamma m_eff:
/// e = exp(-pi beta / omega_d), beta = gamma / 2, omega_d = sqrt(k/m_eff - beta^2).
inline double restitution_for_damping_rate(double gamma, double k, double m_eff) {
  const double beta = 0.5 * gamma;
  const double w2 = k / m_eff - beta * beta;
  require(w2 > 0.0, "restitution_for_damping_rate: overdamped contact (no rebound)");
  return std::exp(-constants::pi * beta / std::sqrt(w2));
}

}  // namespace sinkhole::dem
