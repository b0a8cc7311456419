// Constants the stability tests share (one definition, so the unity build can merge files).
#pragma once

namespace stability_test {
inline constexpr double rho_s = 2650.0;  // grain density, kg/m^3 (Table 5.1)
inline constexpr double d = 1.5e-3;      // grain diameter, m (Table 5.1)
}  // namespace stability_test
