#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dem/LammpsDataFile.h"
#include "dem/LiggghtsPairHistories.h"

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
  EXPECT_EQ(d->atom_id, (std::vector<long>{1, 2, 3}));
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

namespace {
std::string local_dump(long step, const std::string& rows, int count, const std::string& columns =
                           "c_pc[1] c_pc[2] c_pc[3] c_pc[4] c_pc[5] c_pc[6]") {
  return "ITEM: TIMESTEP\n" + std::to_string(step) + "\nITEM: NUMBER OF ENTRIES\n" + std::to_string(count) +
         "\nITEM: BOX BOUNDS ff ff ff\n-0.25 0.25\n0 0.4\n-0.25 0.25\nITEM: ENTRIES " + columns + "\n" + rows;
}
}  // namespace

TEST(LiggghtsPairHistories, ReadsTheLastSnapshot) {
  const auto path = write("pairs.txt", local_dump(0, "1 2 0 1 1 1\n", 1) +
                                           local_dump(6000, "7 3 0 1e-6 -2.5e-7 0\n2 50000 0 0 0 3e-8\n", 2));
  auto h = read_liggghts_pair_histories(path);
  ASSERT_TRUE(h) << h.error();
  ASSERT_EQ(h->size(), 2u);
  EXPECT_EQ(h.value()[0].atom_a, 7);
  EXPECT_EQ(h.value()[0].atom_b, 3);
  EXPECT_DOUBLE_EQ(h.value()[0].shear_m.x, 1e-6);
  EXPECT_DOUBLE_EQ(h.value()[0].shear_m.y, -2.5e-7);
  EXPECT_EQ(h.value()[1].atom_b, 50000);
  EXPECT_DOUBLE_EQ(h.value()[1].shear_m.z, 3e-8);
}

TEST(LiggghtsPairHistories, ErrorsNameTheFileAndLine) {
  auto h = read_liggghts_pair_histories(write("cols.txt", local_dump(0, "1 2 0 1 1\n", 1, "a b c d e")));
  ASSERT_FALSE(h);
  EXPECT_NE(h.error().find("cols.txt:9: expected 6 columns"), std::string::npos) << h.error();
  h = read_liggghts_pair_histories(write("short.txt", local_dump(0, "1 2 0 1 1 1\n", 2)));
  ASSERT_FALSE(h);
  EXPECT_NE(h.error().find("short.txt:10: file ends after 1 of 2 entries"), std::string::npos) << h.error();
  h = read_liggghts_pair_histories(write("ids.txt", local_dump(0, "1.5 2 0 1 1 1\n", 1)));
  ASSERT_FALSE(h);
  EXPECT_NE(h.error().find("ids.txt:10: atom ids must be"), std::string::npos) << h.error();
  h = read_liggghts_pair_histories(write("nan.txt", local_dump(0, "1 2 0 nan 1 1\n", 1)));
  ASSERT_FALSE(h);
  EXPECT_NE(h.error().find("nan.txt:10:"), std::string::npos) << h.error();
  h = read_liggghts_pair_histories(write("data.txt", "LIGGGHTS data file\n\n3 atoms\n"));
  ASSERT_FALSE(h);
  EXPECT_NE(h.error().find("not a LAMMPS dump local file"), std::string::npos) << h.error();
}
