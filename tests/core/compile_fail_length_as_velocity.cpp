// Must NOT compile: a length passed where a velocity is expected (tests/core/CMakeLists.txt
// builds this with ctest WILL_FAIL semantics).
#include <sinkhole/core/units.hpp>

namespace u = sinkhole::units;
static double needs_velocity(u::velocity v) { return v.value(); }

int main() {
  u::length d = 0.96 * u::mm;
#ifdef SINKHOLE_COMPILE_FAIL
  return static_cast<int>(needs_velocity(d));
#else
  return static_cast<int>(needs_velocity(d / (1.0 * u::s)));
#endif
}
