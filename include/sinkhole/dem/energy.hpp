#pragma once
// Energy bookkeeping of a System (joules). Kinetic and elastic energies are the state after the
// last step; the dissipated, removed and external-work terms are cumulative since the system
// was created (or since reset_energy_ledger()). With energy tracking on,
//   kinetic + elastic + dissipated - external_work + removed
// stays constant up to the integration error (balance()).
namespace sinkhole::dem {

struct Energy {
  double kinetic_translational = 0.0;
  double kinetic_rotational = 0.0;
  double elastic_normal = 0.0;
  double elastic_tangential = 0.0;
  double elastic_rolling = 0.0;
  double dissipated_viscous = 0.0;   // contact dashpots (normal, tangential, rolling)
  double dissipated_local = 0.0;     // PFC local non-viscous damping
  double dissipated_friction = 0.0;  // Coulomb sliding and rolling slip
  double external_work = 0.0;        // work of the effects' forces (gravity, drag, ...)
  double removed = 0.0;              // kinetic energy carried out by eroded grains

  double kinetic() const { return kinetic_translational + kinetic_rotational; }
  double elastic() const { return elastic_normal + elastic_tangential + elastic_rolling; }
  double dissipated() const { return dissipated_viscous + dissipated_local + dissipated_friction; }
  double mechanical() const { return kinetic() + elastic(); }
  /// Conserved sum: changes only by integration error.
  double balance() const { return mechanical() + dissipated() - external_work + removed; }
};

}  // namespace sinkhole::dem
