// Bad input and faults, through the real command line as a user meets them: every refusal is
// a clear message on stderr naming the file and the key or place, with the documented exit
// code (0 done, 1 a run failed, 2 refused input, 3 an invalid mesh), and never a signal, a
// hang, a NaN reported as done, or a complete earlier file lost.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "../support/CommandRun.h"
#include "../support/SmallCases.h"
#include "design/OutputLock.h"

using plowshare::test::CommandLimits;
using plowshare::test::CommandOutcome;
using plowshare::test::drop_scenario_toml;
using plowshare::test::file_text;
using plowshare::test::fresh_folder;
using plowshare::test::run_design_study;
using plowshare::test::small_study_toml;
namespace fs = std::filesystem;

namespace {

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

// A clean refusal: exited with `code`, said why on stderr with every piece of `expected`.
void expect_refused(const CommandOutcome& o, int code, const std::vector<std::string>& expected) {
  EXPECT_FALSE(o.hung);
  EXPECT_TRUE(o.exited) << "signal " << o.signal << "\n" << o.err;
  EXPECT_EQ(o.exit_code, code) << o.err << o.out;
  for (const auto& e : expected) EXPECT_TRUE(has(o.err, e)) << "missing '" << e << "' in:\n" << o.err << o.out;
}

// A binary STL tetrahedron whose apex is `apex`.
void write_tetrahedron_stl(const fs::path& path, float ax, float ay, float az) {
  std::ofstream f(path, std::ios::binary);
  const char header[80] = {};
  f.write(header, 80);
  const std::uint32_t n = 4;
  f.write(reinterpret_cast<const char*>(&n), 4);
  const float p[4][3] = {{0, 0, 0}, {0.1f, 0, 0}, {0, 0.1f, 0}, {ax, ay, az}};
  const int t[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& tri : t) {
    const float normal[3] = {};
    f.write(reinterpret_cast<const char*>(normal), 12);
    for (int c : tri) f.write(reinterpret_cast<const char*>(p[c]), 12);
    const std::uint16_t attribute = 0;
    f.write(reinterpret_cast<const char*>(&attribute), 2);
  }
}

const std::string kDrop = drop_scenario_toml("0.02", "checkpoint_every_s = 0.005\n");

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) ADD_FAILURE() << "no '" << from << "' to replace";
  else text.replace(at, from.size(), to);
  return text;
}

const std::string kStudy = small_study_toml("bad", "[[design]]\npreset = \"original\"\n");

}  // namespace

TEST(BadInput, MeshesWithNonFiniteOrImpossibleValuesAreRefusedByName) {
  const fs::path dir = fresh_folder("plowshare-bad-meshes");
  write_tetrahedron_stl(dir / "inf.stl", 0, 0, std::numeric_limits<float>::infinity());
  write_tetrahedron_stl(dir / "nan.stl", 0, 0, std::numeric_limits<float>::quiet_NaN());
  std::ofstream(dir / "huge.ply") << "ply\nformat ascii 1.0\ncomment plowshare patch 0 left_face\n"
                                     "element vertex 100000000000\nproperty double x\nproperty double y\n"
                                     "property double z\nelement face 1\nproperty list uchar uint vertex_indices\n"
                                     "property ushort patch\nend_header\n0 0 0\n";
  std::ofstream(dir / "patch.ply") << "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\n"
                                      "property double y\nproperty double z\nelement face 1\n"
                                      "property list uchar uint vertex_indices\nproperty ushort patch\n"
                                      "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 4000000000\n";
  expect_refused(run_design_study({"inspect", "inf.stl"}, dir), 2, {"inf.stl", "vertex 3", "not a finite number"});
  expect_refused(run_design_study({"inspect", "nan.stl"}, dir), 2, {"nan.stl", "vertex 3", "not a finite number"});
  expect_refused(run_design_study({"inspect", "huge.ply"}, dir), 2, {"huge.ply", "100000000000 vertices"});
  expect_refused(run_design_study({"inspect", "patch.ply"}, dir), 2, {"patch.ply", "face 0", "patch 4000000000"});
  // The same file as a study's design and as a scenario's mesh wall.
  std::ofstream(dir / "study.toml") << replaced(kStudy, "preset = \"original\"", "mesh = \"inf.stl\"");
  expect_refused(run_design_study({"study.toml", "--designs-only"}, dir), 2, {"inf.stl", "not a finite number"});
  std::ofstream(dir / "mesh.toml") << kDrop +
                                          "[[mesh]]\nname = \"blade\"\nmaterial = \"soda\"\nfile = \"inf.stl\"\n";
  expect_refused(run_design_study({"dem", "mesh.toml", "--out", "m.h5"}, dir), 2, {"inf.stl", "not a finite number"});
}

TEST(BadInput, ScenarioValuesOutOfTheirPhysicalRangeAreRefusedWithTheKey) {
  const fs::path dir = fresh_folder("plowshare-bad-values");
  const std::pair<std::string, std::string> cases[] = {
      {"-9.81]", "-1e308]"},
      {"time_step_s = 1e-5", "time_step_s = 1.0"},
      {"density_kg_m3 = 2200", "density_kg_m3 = 1e-300"},
      {"radius_m = 0.002", "radius_m = 1e-300"},
      {"position_m = [0.0, 0.0, 0.003]", "position_m = [0.0, 0.0, 0.003]\nfamily = -1"},
  };
  const char* keys[] = {"gravity_m_s2", "time_step_s", "density_kg_m3", "radius_m", "family"};
  for (std::size_t k = 0; k < std::size(cases); ++k) {
    std::ofstream(dir / "s.toml") << replaced(kDrop, cases[k].first, cases[k].second);
    const CommandOutcome o = run_design_study({"dem", "s.toml", "--out", "s.h5"}, dir);
    expect_refused(o, 2, {"s.toml:", keys[k]});
    EXPECT_FALSE(fs::exists(dir / "s.h5")) << keys[k];
  }
  // A particle outside a closed box.
  std::ofstream(dir / "box.toml") << kDrop +
                                         "[[wall]]\nname = \"bin\"\nkind = \"box\"\nmaterial = \"soda\"\n"
                                         "min_m = [-0.1, -0.1, 0.01]\nmax_m = [0.1, 0.1, 0.2]\n";
  expect_refused(run_design_study({"dem", "box.toml", "--out", "box.h5"}, dir), 2,
                 {"box.toml", "particle 0", "outside the closed face z- of box wall 'bin'"});
  // A folder given as the scenario.
  fs::create_directories(dir / "folder.toml");
  expect_refused(run_design_study({"dem", "folder.toml"}, dir), 2, {"folder.toml", "is a folder"});
  // A lattice that would need the machine's memory, and a study cell of too fine a grain.
  std::ofstream(dir / "big.toml") << kDrop +
                                         "[[insert]]\nkind = \"hcp\"\ntemplate = \"grain\"\n"
                                         "region = { shape = \"box\", min_m = [-50, -50, 0.01], max_m = [50, 50, 100] }\n";
  expect_refused(run_design_study({"dem", "big.toml", "--out", "b.h5"}, dir), 2, {"big.toml:", "max_particles"});
  std::ofstream(dir / "fine.toml") << replaced(kStudy, "particle_radius_m = 0.02", "particle_radius_m = 0.0001");
  expect_refused(run_design_study({"fine.toml"}, dir), 2, {"fidelity.max_spheres", "spheres"});
  std::ofstream(dir / "dots.toml") << replaced(kStudy, "name = \"bad\"", "name = \"..\"");
  expect_refused(run_design_study({"dots.toml", "--designs-only"}, dir), 2, {"dots.toml:3", "study.name"});
}

TEST(BadInput, OutputsThatCannotBeWrittenAreRefusedByPath) {
  const fs::path dir = fresh_folder("plowshare-bad-outputs");
  std::ofstream(dir / "a-file") << "not a folder";
  std::ofstream(dir / "study.toml") << kStudy;
  expect_refused(run_design_study({"study.toml", "--out", "a-file", "--designs-only"}, dir), 2,
                 {"a-file exists and is not a folder"});
  fs::create_directories(dir / "out2");
  std::ofstream(dir / "out2" / "runs") << "a file where the runs folder goes";
  expect_refused(run_design_study({"study.toml", "--out", "out2"}, dir), 2, {"out2/runs exists and is not a folder"});
  std::ofstream(dir / "drop.toml") << kDrop;
  expect_refused(run_design_study({"dem", "drop.toml", "--out", "a-file/drop.h5"}, dir), 2,
                 {"a-file exists and is not a folder"});
}

TEST(BadInput, AFullDiskIsAClearErrorAndLeavesNoHalfWrittenFile) {
  const fs::path dir = fresh_folder("plowshare-bad-full-disk");
  CommandLimits full;
  full.file_size_bytes = 20000;  // a few kB: every mesh and run file below is larger
  for (const char* name : {"blade.stl", "blade.ply", "blade.obj"}) {
    const CommandOutcome o = run_design_study({"geometry", "--preset", "original", "--out", name}, dir, full);
    EXPECT_TRUE(o.exited) << name << " signal " << o.signal;
    EXPECT_NE(o.exit_code, 0) << name << o.out;
    EXPECT_TRUE(has(o.err, "writing failed")) << name << ": " << o.err;
    EXPECT_FALSE(fs::exists(dir / name)) << name;
  }
  std::ofstream(dir / "study.toml") << kStudy;
  const CommandOutcome study = run_design_study({"study.toml", "--designs-only"}, dir, full);
  EXPECT_TRUE(study.exited) << "signal " << study.signal;
  EXPECT_NE(study.exit_code, 0);
  EXPECT_TRUE(has(study.err, "writing failed") || has(study.err, "cannot write")) << study.err;

  // The study's run file on a full disk: a failed run (exit 1), no crash at exit, and the
  // study completes once there is room.
  CommandLimits room_for_meshes;
  room_for_meshes.file_size_bytes = 400000;  // the meshes fit, the run's HDF5 file does not
  const CommandOutcome run = run_design_study({"study.toml"}, dir, room_for_meshes);
  EXPECT_TRUE(run.exited) << "signal " << run.signal << run.err;
  EXPECT_EQ(run.exit_code, 1) << run.err << run.out;
  EXPECT_TRUE(has(run.err, "the run failed")) << run.err;
  EXPECT_EQ(run_design_study({"study.toml"}, dir).exit_code, 0);

  // A complete run file stays what it was when a later run on the same output fails.
  std::ofstream(dir / "drop.toml") << replaced(kDrop, "duration_s = 0.02", "duration_s = 0.2");
  const CommandOutcome first = run_design_study({"dem", "drop.toml", "--out", "drop.h5"}, dir);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string complete = file_text(dir / "drop.h5");
  CommandLimits small;
  small.file_size_bytes = 60000;
  const CommandOutcome failed = run_design_study({"dem", "drop.toml", "--out", "drop.h5"}, dir, small);
  EXPECT_TRUE(failed.exited) << "signal " << failed.signal << failed.err;
  EXPECT_EQ(failed.exit_code, 1) << failed.err << failed.out;
  EXPECT_TRUE(has(failed.err, "the run failed")) << failed.err;
  EXPECT_FALSE(has(failed.out, "done")) << failed.out;
  EXPECT_EQ(file_text(dir / "drop.h5"), complete);
}

TEST(BadInput, AKilledOrConcurrentDemRunNeverTouchesTheCompleteFile) {
  const fs::path dir = fresh_folder("plowshare-bad-killed-dem");
  std::ofstream(dir / "drop.toml") << kDrop;
  ASSERT_EQ(run_design_study({"dem", "drop.toml", "--out", "drop.h5"}, dir).exit_code, 0);
  const std::string complete = file_text(dir / "drop.h5");
  ASSERT_FALSE(complete.empty());
  CommandLimits kill;
  kill.environment = {"PLOWSHARE_FAULT_KILL_AFTER_CHECKPOINT=1"};
  const CommandOutcome killed = run_design_study({"dem", "drop.toml", "--out", "drop.h5"}, dir, kill);
  EXPECT_EQ(killed.signal, SIGKILL) << killed.err;
  EXPECT_EQ(file_text(dir / "drop.h5"), complete);
  // A second instance on the same output while the first holds it.
  std::string why;
  const auto first = plowshare::design::OutputLock::acquire(dir / ".drop.h5.lock", why);
  ASSERT_TRUE(first) << why;
  expect_refused(run_design_study({"dem", "drop.toml", "--out", "drop.h5"}, dir), 2, {"in use by another design-study"});
  EXPECT_EQ(file_text(dir / "drop.h5"), complete);
}

TEST(BadInput, AStudyFolderServesOneStudyAtATimeAndADamagedRunIsDoneAgain) {
  const fs::path dir = fresh_folder("plowshare-bad-study-folder");
  std::ofstream(dir / "study.toml") << kStudy;
  ASSERT_EQ(run_design_study({"study.toml"}, dir).exit_code, 0);
  {
    std::string why;
    const auto held = plowshare::design::OutputLock::acquire(dir / "results" / ".lock", why);
    ASSERT_TRUE(held) << why;
    expect_refused(run_design_study({"study.toml"}, dir), 2, {"in use by another design-study"});
  }
  // A run file cut short after its record was written is not reused.
  const fs::path h5 = dir / "results" / "runs" / "original.h5";
  fs::resize_file(h5, fs::file_size(h5) / 2);
  const CommandOutcome again = run_design_study({"study.toml"}, dir);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(has(again.out, "original.h5 is damaged or incomplete: the run is done again")) << again.out;
  EXPECT_FALSE(has(again.out, "reused")) << again.out;
}
