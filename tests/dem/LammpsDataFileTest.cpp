#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dem/LammpsDataFile.h"

using namespace plowshare::dem;
namespace fs = std::filesystem;

namespace {
std::string write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "plowshare-lammps-data" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}
const char* kHeader = "LIGGGHTS data file\n\n3 atoms\n2 atom types\n\n0 0.1 xlo xhi\n0 0.2 ylo yhi\n0 0.3 zlo zhi\n\nAtoms\n\n";
}  // namespace

TEST(LammpsDataFile, ReadsAtomsAndVelocitiesInIdOrder) {
  const auto path = write("ok.data", std::string(kHeader) +
      "3 1 0.004 2200 0.03 0.02 0.01 0 0 0\n"
      "1 2 0.002 2200.0 0.01 0.02 0.03\n"
      "2 1 4.0e-03 2200 1e-2 2e-2 3e-2 0 0 0\n"
      "\nVelocities\n\n"
      "1 1 2 3 4 5 6\n3 -1 0 0 0 0 0.5\n2 0 0 0 0 0 0\n");
  auto d = read_lammps_granular_data(path);
  ASSERT_TRUE(d) << d.error();
  ASSERT_EQ(d->particles.size(), 3u);
  EXPECT_DOUBLE_EQ(d->particles[0].radius_m, 0.001);
  EXPECT_EQ(d->particles[0].material, 1u);
  EXPECT_DOUBLE_EQ(d->particles[0].velocity_m_s.y, 2.0);
  EXPECT_DOUBLE_EQ(d->particles[0].omega_rad_s.z, 6.0);
  EXPECT_DOUBLE_EQ(d->particles[2].position_m.x, 0.03);
  EXPECT_DOUBLE_EQ(d->particles[2].omega_rad_s.z, 0.5);
  EXPECT_DOUBLE_EQ(d->box_hi_m.z, 0.3);
}

TEST(LammpsDataFile, ErrorsNameTheLine) {
  auto d = read_lammps_granular_data(write("bad.data", std::string(kHeader) + "1 1 0.004 2200 0.01 0.02\n"));
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().find("bad.data:12: expected 'id type diameter density x y z'"), std::string::npos) << d.error();
  d = read_lammps_granular_data(write("short.data", std::string(kHeader) + "1 1 0.004 2200 0.01 0.02 0.03\n"));
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().find("header says 3 atoms, Atoms section has 1"), std::string::npos) << d.error();
  EXPECT_FALSE(read_lammps_granular_data("/nonexistent/file.data"));
}
