// An outside project: includes the umbrella header from the installed package.
#include <sinkhole/sinkhole.hpp>

int main() {
  auto d = sinkhole::units::parse<sinkhole::units::length>("0.96 mm");
  return d.value() > 0.0 ? 0 : 1;
}
