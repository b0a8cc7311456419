#pragma once
// The void-ratio relations every permeability in the engine uses, on raw doubles (no range
// checks: the unit-checked, validating forms are analytical::void_ratio and
// analytical::kozeny_carman_void_function; the Darcy grid calls these per cell after clamping n).
namespace sinkhole {

/// Void ratio e = n / (1 - n) of a porosity n in (0, 1).
inline double void_ratio_of(double porosity) { return porosity / (1.0 - porosity); }

/// f(e) = e^3 / (1 + e), the void-ratio dependence of Kozeny–Carman (Sec. 5.2.3, Eq. 7.14).
inline double kozeny_carman_shape(double e) { return e * e * e / (1.0 + e); }

}  // namespace sinkhole
