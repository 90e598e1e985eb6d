// The study command end to end: every design built, checked and written, study.json written
// atomically; a tiny sphere study simulated, ranked, reused when unchanged and resumed after an
// interruption; a tiny corn-starch (clump) study simulated.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include <signal.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include "../support/Hdf5Reading.h"
#include "../support/SmallCases.h"
#include "design/StudyRunner.h"
#include "geometry/MeshIO.h"
#include "geometry/Primitives.h"

using namespace plowshare::design;
namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(read_file(p)); }

// A fresh folder of that name in the temporary directory.
fs::path empty_folder(const char* name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

using plowshare::test::h5_has;

const std::string kTinyStudy =
    plowshare::test::small_study_toml("tiny-run", "[[design]]\npreset = \"original\"\n[[design]]\npreset = \"variant2\"\n");

}  // namespace

TEST(StudyRunner, TinyStudyRunsRanksReusesAndResumes) {
  const fs::path dir = empty_folder("plowshare-study-run");
  std::ofstream(dir / "study.toml") << kTinyStudy;
  const fs::path results = dir / "results";
  std::ostringstream out, err;
  ASSERT_EQ(run_study(dir / "study.toml", {}, out, err), 0) << err.str() << out.str();
  for (const char* name : {"original", "variant2"}) {
    const fs::path h5 = results / "runs" / (std::string(name) + ".h5");
    EXPECT_TRUE(fs::exists(results / "runs" / (std::string(name) + ".json"))) << name;
    EXPECT_TRUE(fs::exists(results / "runs" / (std::string(name) + ".xdmf"))) << name;
    EXPECT_TRUE(fs::exists(results / "runs" / (std::string(name) + ".forcemap.xdmf"))) << name;
    EXPECT_TRUE(h5_has(h5, "/metrics")) << name;
    EXPECT_TRUE(h5_has(h5, "/metrics/load_history")) << name;
    EXPECT_TRUE(h5_has(h5, "/force_map/mean_force_n")) << name;
  }
  EXPECT_TRUE(fs::is_empty(results / "runs" / ".inflight"));
  // The report follows the study (its content: tests/design/report).
  const std::string report = read_file(results / "report.html");
  EXPECT_NE(report.find("<tr data-design=\"original\">"), std::string::npos);
  EXPECT_NE(report.find("<tr data-design=\"variant2\">"), std::string::npos);

  auto study_json = [&] { return read_json(results / "study.json"); };
  const auto j = study_json();
  EXPECT_EQ(j["stages"]["simulation"], "done");
  EXPECT_EQ(j["stages"]["full_mixer"]["promoted"].size(), 1u);
  EXPECT_NE(j["stages"]["full_mixer"]["status"].get<std::string>().find("pending"), std::string::npos);
  for (const auto& d : j["designs"]) {
    const auto& m = d["simulation"]["metrics"];
    EXPECT_EQ(m["revolutions"], 1) << d["name"];
    // The blade ploughs through 31 kg of powder: a moment of tens of N m, pushing powder
    // outward (a positive sideways force). With 425 grains of 20 mm the net axial force does
    // not cancel yet; it is only required to be finite here.
    const double moment = m["moment_max_nm"]["mean"].get<double>();
    const double lateral = m["lateral_force_at_bottom_n"]["mean"].get<double>();
    EXPECT_GT(moment, 1.0) << d["name"];
    EXPECT_LT(moment, 1000.0) << d["name"];
    EXPECT_GT(lateral, 0.0) << d["name"];
    EXPECT_TRUE(std::isfinite(m["net_axial_force_at_bottom_n"]["mean"].get<double>())) << d["name"];
    EXPECT_FALSE(d["simulation"]["reused"].get<bool>());
    // The force map is in the blade's rest frame (rod along +x, moving towards -z): the powder
    // pushes the working faces back, along +z, over the whole revolution. (Summed in the world
    // frame, a revolution would cancel the x and z parts.)
    for (const auto& p : d["simulation"]["patch_forces"]) {
      if (p["patch"] != "left_face" && p["patch"] != "right_face") continue;
      const double fz = p["mean_force_n"][2].get<double>();
      EXPECT_GT(fz, 0.5 * p["mean_force_magnitude_n"].get<double>()) << d["name"] << " " << p["patch"];
    }
    EXPECT_GE(d["pareto_rank"].get<int>(), 1);
  }
  // The revolution is shown once on the progress output (here at the run's last progress
  // call: the run is shorter than the 10 s between progress lines), with the summary's figures.
  for (const auto& d : j["designs"]) {
    const std::string line_start = "    " + d["name"].get<std::string>() + ": revolution 1 of 1 (t ";
    EXPECT_EQ(count_of(out.str(), line_start), 1u) << out.str();
    const auto at = out.str().find(line_start);
    ASSERT_NE(at, std::string::npos) << out.str();
    const std::string line = out.str().substr(at, out.str().find('\n', at) - at);
    char moment[32];
    std::snprintf(moment, sizeof moment, "moment max %.3g N m,",
                  d["simulation"]["metrics"]["moment_max_nm"]["mean"].get<double>());
    EXPECT_NE(line.find(moment), std::string::npos) << line;
    EXPECT_EQ(line.find("means of"), std::string::npos) << line;  // one revolution: no means yet
  }
  // The 40 mm grains cannot pass the blades' 10 mm gap to the wall: said once per design,
  // before its run, and kept in its run record.
  const std::string too_large = "warning: a grain is 40 mm across, more than the 10 mm radial gap";
  EXPECT_EQ(count_of(out.str(), too_large), 2u) << out.str();
  for (const char* name : {"original", "variant2"}) {
    const auto warnings = read_json(results / "runs" / (std::string(name) + ".json"))["warnings"];
    EXPECT_EQ(count_of(warnings.dump(), "a grain is 40 mm across"), 1u) << name << " " << warnings.dump();
  }
  const std::string ranking = read_file(results / "ranking.csv");
  EXPECT_EQ(count_of(ranking, "\n"), 3u) << ranking;  // header and two designs

  // Unchanged inputs, other thread count: both runs reused, the same table.
  std::ofstream(dir / "study.toml") << replaced(kTinyStudy, "threads = 1", "threads = 2");
  std::ostringstream again;
  ASSERT_EQ(run_study(dir / "study.toml", {}, again, err), 0) << err.str();
  EXPECT_EQ(count_of(again.str(), ": reused (inputs unchanged"), 2u) << again.str();
  EXPECT_EQ(count_of(again.str(), too_large), 2u) << again.str();  // a reused run's cell is the same
  EXPECT_EQ(read_file(results / "ranking.csv"), ranking);
  EXPECT_TRUE(study_json()["designs"][0]["simulation"]["reused"].get<bool>());
  // Back to one thread for the runs below: a test on two threads must be a "Threaded" one.
  std::ofstream(dir / "study.toml") << kTinyStudy;

  // A run whose record is gone (files in runs/, no record anywhere), and a stray
  // in-flight file: only that design runs again, and the in-flight folder is cleared.
  fs::remove(results / "runs" / "variant2.json");
  std::ofstream(results / "runs" / ".inflight" / "original.h5") << "half a file";
  std::ostringstream resumed;
  ASSERT_EQ(run_study(dir / "study.toml", {}, resumed, err), 0) << err.str();
  EXPECT_EQ(count_of(resumed.str(), ": reused (inputs unchanged"), 1u) << resumed.str();
  EXPECT_NE(resumed.str().find("run variant2: "), std::string::npos);
  EXPECT_TRUE(fs::is_empty(results / "runs" / ".inflight"));

  // A study stopped while it published a finished run: the record is in flight, the .h5 and
  // .xdmf were not moved yet, the force-map XDMF was. The run is not done again: its
  // publishing is completed and the table is the same.
  const fs::path runs = results / "runs";
  const std::string ranking_before = read_file(results / "ranking.csv");
  for (const char* ext : {".json", ".h5", ".xdmf"})
    fs::rename(runs / (std::string("variant2") + ext), runs / ".inflight" / (std::string("variant2") + ext));
  std::ostringstream published;
  ASSERT_EQ(run_study(dir / "study.toml", {}, published, err), 0) << err.str();
  EXPECT_EQ(count_of(published.str(), ": reused (inputs unchanged"), 2u) << published.str();
  EXPECT_EQ(count_of(published.str(), "it had finished when the study was stopped"), 1u) << published.str();
  for (const char* ext : {".json", ".h5", ".xdmf", ".forcemap.xdmf"})
    EXPECT_TRUE(fs::exists(runs / (std::string("variant2") + ext))) << ext;
  EXPECT_TRUE(fs::is_empty(runs / ".inflight"));
  EXPECT_EQ(read_file(results / "ranking.csv"), ranking_before);
  // Same input, one thread as the first time: the engine is deterministic, so is the table.
  std::ofstream(dir / "study.toml") << kTinyStudy;
  StudyRunOptions rerun;
  rerun.rerun = true;
  std::ostringstream forced;
  ASSERT_EQ(run_study(dir / "study.toml", rerun, forced, err), 0) << err.str();
  EXPECT_EQ(count_of(forced.str(), ": reused"), 0u) << forced.str();
  EXPECT_EQ(read_file(results / "ranking.csv"), ranking);

  // A changed fidelity changes the hash: nothing is reused.
  std::ofstream(dir / "study.toml") << replaced(kTinyStudy, "output_interval_s = 0.002", "output_interval_s = 0.004");
  std::ostringstream rehashed;
  ASSERT_EQ(run_study(dir / "study.toml", {}, rehashed, err), 0) << err.str();
  EXPECT_EQ(count_of(rehashed.str(), ": reused"), 0u) << rehashed.str();
}

// kill -9 in the middle of a run: started again, the study continues that run from its last
// checkpoint and ends with the table of a study that never stopped.
TEST(StudyRunner, OnlyRunsTheNamedDesignsAndKeepsTheOthersRunsInFlight) {
  // A long study finished design by design in one folder: --only variant2 runs that design and
  // ranks it alone, leaving the original out (its run in flight untouched); a second call
  // without --only reuses variant2 and runs the original. An unknown name is refused.
  const fs::path dir = empty_folder("plowshare-study-only");
  std::ofstream(dir / "study.toml") << kTinyStudy;
  const fs::path results = dir / "results";
  const fs::path inflight = results / "runs" / ".inflight";
  fs::create_directories(inflight);
  std::ofstream(inflight / "original.checkpoint") << "a run in flight";
  std::ofstream(inflight / "stray.h5") << "not a design of the study";
  StudyRunOptions only;
  only.only = {"variant2"};
  std::ostringstream out, err;
  ASSERT_EQ(run_study(dir / "study.toml", only, out, err), 0) << err.str() << out.str();
  EXPECT_NE(out.str().find("run original: not run (not among --only"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("run variant2: "), std::string::npos) << out.str();
  EXPECT_FALSE(fs::exists(results / "runs" / "original.h5"));
  EXPECT_TRUE(fs::exists(results / "runs" / "variant2.h5"));
  EXPECT_TRUE(fs::exists(inflight / "original.checkpoint"));
  EXPECT_FALSE(fs::exists(inflight / "stray.h5"));
  EXPECT_EQ(count_of(read_file(results / "ranking.csv"), "\n"), 2u);  // header and variant2
  const auto partial = read_json(results / "study.json");
  EXPECT_EQ(partial["designs"][0]["simulation"], "not run (not among --only)");
  EXPECT_NE(partial["stages"]["simulation"].get<std::string>().find("partial"), std::string::npos);

  // The original's turn (the stand-in for its checkpoint removed first).
  fs::remove(inflight / "original.checkpoint");
  std::ostringstream rest;
  ASSERT_EQ(run_study(dir / "study.toml", {}, rest, err), 0) << err.str() << rest.str();
  EXPECT_EQ(count_of(rest.str(), ": reused (inputs unchanged"), 1u) << rest.str();
  EXPECT_NE(rest.str().find("run original: "), std::string::npos);
  EXPECT_EQ(count_of(read_file(results / "ranking.csv"), "\n"), 3u);
  EXPECT_EQ(read_json(results / "study.json")["stages"]["simulation"], "done");

  StudyRunOptions unknown;
  unknown.only = {"variant3"};
  std::ostringstream refused;
  EXPECT_EQ(run_study(dir / "study.toml", unknown, out, refused), 2);
  EXPECT_NE(refused.str().find("--only variant3"), std::string::npos) << refused.str();
  EXPECT_NE(refused.str().find("original, variant2"), std::string::npos) << refused.str();
  fs::remove_all(dir);
}

TEST(StudyRunner, AStudyKilledMidRunContinuesTheRunFromItsCheckpoint) {
  const fs::path dir = empty_folder("plowshare-study-killed");
  fs::create_directories(dir / "whole");
  fs::create_directories(dir / "killed");
  std::string study = replaced(kTinyStudy, "[[design]]\npreset = \"variant2\"\n", "");
  study = replaced(study, "snapshot_interval_s = 0.02\n", "snapshot_interval_s = 0.02\ncheckpoint_interval_s = 0.1\n");
  std::ofstream(dir / "whole" / "study.toml") << study;
  std::ofstream(dir / "killed" / "study.toml") << study;
  std::ostringstream out, err;
  ASSERT_EQ(run_study(dir / "whole" / "study.toml", {}, out, err), 0) << err.str();

  // The real design-study in a process of its own (exec'd, so no fork after OpenMP), killed
  // with SIGKILL right after its first checkpoint (t = 0.1 s of 0.65 s) is on disk by the
  // engine's fault injection: the same state every time, where a kill from outside raced it.
  const std::string binary = std::string(PLOWSHARE_BINARY_DIR) + "/design-study";
  const std::string study_file = (dir / "killed" / "study.toml").string();
  std::vector<std::string> env_text = {"PLOWSHARE_FAULT_KILL_AFTER_CHECKPOINT=1"};
  for (char** e = environ; *e; ++e)
    if (std::string(*e).rfind("PLOWSHARE_FAULT_", 0) != 0) env_text.push_back(*e);
  std::vector<char*> env;
  for (auto& e : env_text) env.push_back(e.data());
  env.push_back(nullptr);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execle(binary.c_str(), binary.c_str(), study_file.c_str(), static_cast<char*>(nullptr), env.data());
    _exit(127);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
      << "expected the kill after the first checkpoint; status " << status << " (127: " << binary << " did not start)";
  EXPECT_TRUE(fs::exists(dir / "killed" / "results" / "runs" / ".inflight" / "original.checkpoint"));
  EXPECT_FALSE(fs::exists(dir / "killed" / "results" / "runs" / "original.json"));

  std::ostringstream again;
  ASSERT_EQ(run_study(dir / "killed" / "study.toml", {}, again, err), 0) << err.str();
  // The kill came right after the checkpoint's HDF5 flush: the run continues from it, and the
  // table is that of the study that never stopped.
  const bool continued = again.str().find("continued from its checkpoint at t = ") != std::string::npos;
  EXPECT_TRUE(continued) << again.str();
  EXPECT_EQ(again.str().find("the checkpoint could not be continued"), std::string::npos) << again.str();
  EXPECT_NE(again.str().find("a checkpoint of an interrupted run is in runs/.inflight"), std::string::npos);
  EXPECT_EQ(read_file(dir / "killed" / "results" / "ranking.csv"), read_file(dir / "whole" / "results" / "ranking.csv"));
  EXPECT_TRUE(fs::is_empty(dir / "killed" / "results" / "runs" / ".inflight"));
  const auto j = read_json(dir / "killed" / "results" / "study.json");
  EXPECT_EQ(j["designs"][0]["simulation"]["continued_at_s"].size(), continued ? 1u : 0u);
}

TEST(StudyRunner, CornStarchClumpsRunInTheCell) {
  const fs::path dir = empty_folder("plowshare-study-starch");
  std::string study = replaced(kTinyStudy, "library = \"baking_soda\"", "library = \"corn_starch\"");
  study = replaced(study, "[[design]]\npreset = \"variant2\"\n", "");
  study = replaced(study, "[cell]\n", "[cell]\nbulk_fill_fraction = 0.05\n");  // ~150 grains
  std::ofstream(dir / "study.toml") << study;
  std::ostringstream out, err;
  ASSERT_EQ(run_study(dir / "study.toml", {}, out, err), 0) << err.str() << out.str();
  EXPECT_NE(out.str().find(" clumps ("), std::string::npos) << out.str();
  const auto j = read_json(dir / "results" / "study.json");
  ASSERT_EQ(j["designs"].size(), 1u);
  const auto& sim = j["designs"][0]["simulation"];
  EXPECT_EQ(sim["grain_shape"], "clump");
  // Eleven member spheres per grain; the fill mass is the bulk fill at corn starch's 0.34.
  EXPECT_EQ(sim["spheres"].get<std::size_t>(), 11 * sim["grains"].get<std::size_t>());
  const double expected_kg = 0.05 * std::numbers::pi * 0.25 * 0.25 * 0.40 * 0.34 * 1450.0;
  EXPECT_NEAR(sim["fill_mass_kg"].get<double>(), expected_kg, 0.02 * expected_kg);
  EXPECT_GT(sim["metrics"]["moment_max_nm"]["mean"].get<double>(), 1.0);
  EXPECT_EQ(sim["metrics"]["revolutions"], 1);
}

TEST(StudyRunner, WritesEveryDesignAndTheResolvedStudy) {
  const fs::path dir = empty_folder("plowshare-study-runner");
  plowshare::geometry::write_mesh(
      plowshare::geometry::make_box_mesh({0.2, 0.0, 0.0}, {0.05, 0.2, 0.01}, 0.01), dir / "paddle.stl");
  std::ofstream(dir / "study.toml") << R"(
[study]
name = "tiny"
output_folder = "results"
[material]
library = "corn_starch"
[[design]]
preset = "variant2"
set = { sweep_angle_deg = 30 }
[[design]]
mesh = "paddle.stl"
[[family]]
name = "v1"
preset = "variant1"
vary = { tilt_deg = [25, 35] }
[fidelity]
law_precision = "mixed"
)";
  std::ostringstream out, err;
  StudyRunOptions designs_only;
  designs_only.designs_only = true;
  const int code = run_study(dir / "study.toml", designs_only, out, err);
  EXPECT_EQ(code, 0) << err.str();
  EXPECT_NE(out.str().find("no simulations (--designs-only)"), std::string::npos);
  for (const char* name : {"variant2", "paddle", "v1_tilt_deg_25", "v1_tilt_deg_35"}) {
    EXPECT_TRUE(fs::exists(dir / "results" / "designs" / (std::string(name) + ".stl"))) << name;
    EXPECT_TRUE(fs::exists(dir / "results" / "designs" / (std::string(name) + ".ply"))) << name;
  }
  const auto j = read_json(dir / "results" / "study.json");
  EXPECT_EQ(j["material"]["name"], "corn_starch");
  EXPECT_EQ(j["fidelity"]["law_precision"], "mixed");
  EXPECT_NE(out.str().find(", sphere pairs in mixed -> "), std::string::npos) << out.str();
  ASSERT_EQ(j["designs"].size(), 4u);
  EXPECT_DOUBLE_EQ(j["designs"][0]["parameters"]["sweep_angle_deg"].get<double>(), 30.0);
  EXPECT_TRUE(j["designs"][1]["geometry"]["checks"]["valid_solid"].get<bool>());
  EXPECT_EQ(j["stages"]["ranking"], "not run");
  for (const auto& e : fs::directory_iterator(dir / "results")) {
    EXPECT_EQ(e.path().string().find(".partial-"), std::string::npos);
  }
  // --out replaces the study's folder; a bad study is refused with exit 2.
  StudyRunOptions options = designs_only;
  options.output_override = dir / "elsewhere";
  EXPECT_EQ(run_study(dir / "study.toml", options, out, err), 0);
  EXPECT_TRUE(fs::exists(dir / "elsewhere" / "study.json"));
  std::ofstream(dir / "bad.toml") << "[material]\nlibrary = \"baking_soda\"\n";
  std::ostringstream bad;
  EXPECT_EQ(run_study(dir / "bad.toml", {}, out, bad), 2);
  EXPECT_NE(bad.str().find("bad.toml"), std::string::npos);
}
