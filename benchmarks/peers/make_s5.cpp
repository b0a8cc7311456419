// make_s5: writes the S5 start state, BM_Step<3>/10000's settled lattice (benchmarks/dem_packing.hpp:
// 10,000 spheres of 1.5 mm on a jittered simple-cubic lattice, periodic in x and y, on a floor,
// settled at local damping 0.7 until its contact count holds still; 2.92 contacts per grain
// against S1's 1.25), as a LAMMPS data file (atom_style sphere, with velocities and spins) on
// stdout. The output is committed as benchmarks/peers/data/s5_settled.data.gz:
//   build/release/benchmarks/peers/make_s5 | gzip -9 > benchmarks/peers/data/s5_settled.data.gz
#include <cstdio>

#include "../dem_packing.hpp"

int main() {
  const auto sys = sinkhole::bench::settled_packing<3>(10000, 2);
  const auto& p = sys.particles();
  const auto& period = sys.domain().hi;
  std::printf("S5: BM_Step<3>/10000's settled lattice (benchmarks/peers/make_s5), %zu contacts\n\n", sys.contact_count());
  std::printf("%zu atoms\n1 atom types\n\n", p.size());
  std::printf("0 %.17g xlo xhi\n0 %.17g ylo yhi\n0 %.17g zlo zhi\n\nAtoms # sphere\n\n", period[0], period[1], period[2]);
  for (std::size_t i = 0; i < p.size(); ++i)
    std::printf("%zu 1 %.17g %.17g %.17g %.17g %.17g 0 0 0\n", i + 1, 2.0 * p.radius[i], p.mass[i] / sinkhole::dem::sphere_volume(p.radius[i]),
                p.position[i][0], p.position[i][1], p.position[i][2]);
  std::printf("\nVelocities\n\n");
  for (std::size_t i = 0; i < p.size(); ++i)
    std::printf("%zu %.17g %.17g %.17g %.17g %.17g %.17g\n", i + 1, p.velocity[i][0], p.velocity[i][1], p.velocity[i][2],
                p.spin[i][0], p.spin[i][1], p.spin[i][2]);
  return 0;
}
