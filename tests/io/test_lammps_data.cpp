// Tests of io/lammps_data.hpp: the reader of LAMMPS `atom_style sphere` data files.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "sinkhole/io/lammps_data.hpp"

using sinkhole::Error;
using sinkhole::io::LammpsData;
using sinkhole::io::read_lammps_data;

namespace {

// A write_data file of LAMMPS 29 Sep 2021 (atom_style sphere), shortened to three atoms, with
// the id order of the Velocities section differing from the Atoms section as in real files.
const std::string k_header =
    "LAMMPS data file via write_data, version 29 Sep 2021, timestep = 38000\n"
    "\n"
    "3 atoms\n"
    "1 atom types\n"
    "\n"
    "0 0.03 xlo xhi\n"
    "0 0.025 ylo yhi\n"
    "-0.01 0.04 zlo zhi\n"
    "\n";
const std::string k_atoms =
    "Atoms # sphere\n"
    "\n"
    "1 1 0.0015 2650 0.00075 0.0008257023792389261 0.0007499999995406038 0 0 0\n"
    "7 1 0.0015 2650 0.002315808976803746 0.0007500968544542872 0.0007499999890073782 0 0 0\n"
    "3 1 0.002 2500 0.003815809053921793 0.0007499999798086302 0.0007500250299395909 1 -1 0\n";
const std::string k_velocities =
    "\n"
    "Velocities\n"
    "\n"
    "3 0.1 0.2 0.3 4 5 6\n"
    "1 0.00034248900577923643 -0.00010253337847526441 -0.004160385986749953 -3.68 -5.47 2.21\n"
    "7 -1e-3 0 +2e-3 0 0 0\n";

LammpsData parse(const std::string& text) {
  std::istringstream in(text);
  return read_lammps_data(in, "test.data");
}

std::string error_of(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("lammps_data_reads_box_atoms_and_image_flags_in_file_order") {
  const auto data = parse(k_header + k_atoms);
  CHECK(data.size() == 3);
  CHECK(data.xhi == doctest::Approx(0.03));
  CHECK(data.zlo == doctest::Approx(-0.01));
  CHECK(data.id[1] == 7);
  CHECK(data.diameter[2] == doctest::Approx(0.002));
  CHECK(data.density[2] == doctest::Approx(2500));
  CHECK(data.x[0] == doctest::Approx(0.00075));
  CHECK(data.y[1] == doctest::Approx(0.0007500968544542872));
  CHECK(data.ix[2] == 1);
  CHECK(data.iy[2] == -1);
  CHECK_FALSE(data.has_velocities);
  CHECK(data.vx[0] == 0.0);
}

TEST_CASE("lammps_data_mass_is_density_times_sphere_volume") {
  const auto data = parse(k_header + k_atoms);
  const double expected = 2650 * std::numbers::pi / 6 * std::pow(0.0015, 3);  // 4.683e-6 kg
  CHECK(data.mass(0) == doctest::Approx(expected).epsilon(1e-14));
  CHECK(data.mass(0) == doctest::Approx(4.6830e-6).epsilon(1e-4));
}

TEST_CASE("lammps_data_matches_velocities_to_atoms_by_id") {
  const auto data = parse(k_header + k_atoms + k_velocities);
  REQUIRE(data.has_velocities);
  CHECK(data.vz[0] == doctest::Approx(-0.004160385986749953));  // id 1
  CHECK(data.vx[1] == doctest::Approx(-1e-3));                   // id 7
  CHECK(data.vz[1] == doctest::Approx(2e-3));                    // "+2e-3"
  CHECK(data.wz[2] == doctest::Approx(6));                       // id 3
}

TEST_CASE("lammps_data_accepts_seven_column_atoms_and_comments") {
  const std::string atoms =
      "Atoms # sphere\n\n"
      "1 1 1.5e-3 2650 1e-3 2e-3 3e-3   # trailing comment\n"
      "2 1 1.5e-3 2650 4e-3 5e-3 6e-3\n"
      "3 1 1.5e-3 2650 7e-3 8e-3 9e-3\n";
  const auto data = parse(k_header + atoms);
  CHECK(data.z[2] == doctest::Approx(9e-3));
  CHECK(data.ix[0] == 0);
}

TEST_CASE("lammps_data_errors_name_the_line_and_the_problem") {
  SUBCASE("wrong column count") {
    std::string atoms = k_atoms;
    atoms.replace(atoms.find("0.002 2500"), 10, "0.002");
    const auto msg = error_of(k_header + atoms);
    CHECK(msg.find("test.data:14:") != std::string::npos);
    CHECK(msg.find("expected 7 or 10") != std::string::npos);
  }
  SUBCASE("not a number") {
    std::string atoms = k_atoms;
    atoms.replace(atoms.find("2650 0.00075"), 4, "26x0");
    const auto msg = error_of(k_header + atoms);
    CHECK(msg.find("test.data:12:") != std::string::npos);
    CHECK(msg.find("density '26x0'") != std::string::npos);
  }
  SUBCASE("fewer atoms than the header announces") {
    std::string header = k_header;
    header.replace(header.find("3 atoms"), 7, "4 atoms");
    const auto msg = error_of(header + k_atoms + k_velocities);
    CHECK(msg.find("ends after 3 of the 4 atoms") != std::string::npos);
  }
  SUBCASE("more atoms than the header announces") {
    std::string header = k_header;
    header.replace(header.find("3 atoms"), 7, "2 atoms");
    const auto msg = error_of(header + k_atoms);
    CHECK(msg.find("test.data:14:") != std::string::npos);
    CHECK(msg.find("more lines") != std::string::npos);
  }
  SUBCASE("duplicate id") {
    std::string atoms = k_atoms;
    atoms.replace(atoms.find("7 1 0.0015"), 1, "1");
    CHECK(error_of(k_header + atoms).find("duplicate atom id 1") != std::string::npos);
  }
  SUBCASE("velocity for an unknown id") {
    std::string vel = k_velocities;
    vel.replace(vel.find("7 -1e-3"), 1, "9");
    const auto msg = error_of(k_header + k_atoms + vel);
    CHECK(msg.find("test.data:20:") != std::string::npos);
    CHECK(msg.find("atom id 9") != std::string::npos);
  }
  SUBCASE("non-positive diameter") {
    std::string atoms = k_atoms;
    atoms.replace(atoms.find("0.002 2500"), 5, "-0.02");
    CHECK(error_of(k_header + atoms).find("test.data:14: diameter must be positive") !=
          std::string::npos);
  }
  SUBCASE("type beyond the declared types") {
    std::string atoms = k_atoms;
    atoms.replace(atoms.find("7 1 0.0015"), 3, "7 2");
    CHECK(error_of(k_header + atoms).find("atom type 2 outside 1..1") != std::string::npos);
  }
  SUBCASE("another atom style") {
    std::string atoms = k_atoms;
    atoms.replace(0, 14, "Atoms # atomic");
    CHECK(error_of(k_header + atoms).find("atom_style 'atomic'") != std::string::npos);
  }
  SUBCASE("unsupported section") {
    const auto msg = error_of(k_header + "Masses\n\n1 1.0\n\n" + k_atoms);
    CHECK(msg.find("test.data:10: unsupported section 'Masses'") != std::string::npos);
  }
  SUBCASE("missing box") {
    std::string header = k_header;
    header.erase(header.find("0 0.025 ylo yhi\n"), 16);
    CHECK(error_of(header + k_atoms).find("'ylo yhi'") != std::string::npos);
  }
  SUBCASE("triclinic box") {
    std::string header = k_header;
    header.insert(header.find("\n\n", 20) + 1, "0 0 0 xy xz yz\n");
    CHECK(error_of(header + k_atoms).find("triclinic") != std::string::npos);
  }
  SUBCASE("bonds are refused") {
    std::string header = k_header;
    header.insert(header.find("1 atom types"), "2 bonds\n");
    CHECK(error_of(header + k_atoms).find("only atom_style sphere") != std::string::npos);
  }
  SUBCASE("empty input") { CHECK(error_of("").find("empty input") != std::string::npos); }
}

TEST_CASE("lammps_data_file_reader_reports_a_missing_file") {
  CHECK_THROWS_AS(sinkhole::io::read_lammps_data_file("/nonexistent/dir/none.data"), Error);
}
