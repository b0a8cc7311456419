// The README's header-inclusion example, built and run by ctest (readme_example).
#include <sinkhole/analytical.hpp>
#include <iostream>
int main() {
  using namespace sinkhole;
  const auto dp = units::parse<units::length>("0.96 mm");     // unit strings at the edges
  const auto k = analytical::kozeny_carman(dp, 0.38);          // Eq. 3.4, a typed conductivity
  const auto qw = analytical::inflow_3d({k, units::parse<units::length>("76 mm"),
      units::parse<units::length>("20 mm"), units::parse<units::length>("376 mm"),
      units::parse<units::length>("200 mm")});                 // Eq. 4.6, m^3/s
  const auto ratio = analytical::erosion_ratio(units::parse<units::length>("20 mm"), dp);  // Eq. 4.1
  std::cout << "k = " << k << ", Q_w = " << qw << ", q_s/q_w = " << ratio.ratio << "\n";
}
