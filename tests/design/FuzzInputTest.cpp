// Fuzzed input through the real command line: random bytes, truncations and value mutations
// of valid STL, PLY (ASCII and binary), OBJ, study and scenario files. Every case must end
// with a documented exit code (0, 1, 2 or 3), say why on stderr when it is not 0, and never
// end by a signal or hang. The seeds are fixed, so a failure is a case to replay; the fast set
// also runs under the sanitizers, the Slow set is larger.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "../support/CommandRun.h"
#include "../support/SmallCases.h"

using plowshare::test::CommandLimits;
using plowshare::test::CommandOutcome;
using plowshare::test::run_design_study;
namespace fs = std::filesystem;

namespace {

std::string tetrahedron_stl() {
  std::string s(80, '\0');
  auto put = [&](const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); };
  const std::uint32_t n = 4;
  put(&n, 4);
  const float p[4][3] = {{0, 0, 0}, {0.1f, 0, 0}, {0, 0.1f, 0}, {0, 0, 0.1f}};
  const int t[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& tri : t) {
    const float normal[3] = {};
    put(normal, 12);
    for (int c : tri) put(p[c], 12);
    const std::uint16_t attribute = 0;
    put(&attribute, 2);
  }
  return s;
}

std::string tetrahedron_ply(bool binary) {
  std::ostringstream s;
  s << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n"
    << "comment plowshare patch 0 left_face\ncomment plowshare patch 1 back\n"
    << "element vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
    << "element face 4\nproperty list uchar uint vertex_indices\nproperty ushort patch\nend_header\n";
  const double p[4][3] = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1}};
  const std::uint32_t t[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  if (!binary) {
    for (const auto& v : p) s << v[0] << ' ' << v[1] << ' ' << v[2] << '\n';
    for (int f = 0; f < 4; ++f) s << "3 " << t[f][0] << ' ' << t[f][1] << ' ' << t[f][2] << ' ' << f % 2 << '\n';
    return s.str();
  }
  std::string out = s.str();
  for (const auto& v : p) out.append(reinterpret_cast<const char*>(v), 24);
  for (int f = 0; f < 4; ++f) {
    out.push_back(3);
    out.append(reinterpret_cast<const char*>(t[f]), 12);
    const std::uint16_t patch = std::uint16_t(f % 2);
    out.append(reinterpret_cast<const char*>(&patch), 2);
  }
  return out;
}

constexpr const char* kObj = "o tetra\nv 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

constexpr const char* kStudy = R"([study]
name = "fuzz"
threads = 1
[material]
library = "baking_soda"
[cell]
drum_radius_m = 0.25
shaft_acceleration_rad_s2 = 188.5
[fidelity]
particle_radius_m = 0.02
duration_s = 0.65
revolutions_averaged = 1
[[design]]
preset = "variant2"
set = { sweep_angle_deg = 40.0 }
[ranking]
objectives = [ { metric = "lateral_force_at_bottom_n", goal = "maximize" } ]
)";


struct InputKind {
  const char* file;
  std::string text;
  bool is_text;
  std::vector<std::string> args;
};

// One mutation of `base`: random bytes, a truncation or (for text) a number replaced by an
// extreme or a malformed one.
std::string mutate(const std::string& base, bool text, std::mt19937_64& rng) {
  std::string s = base;
  const int kind = int(rng() % (text ? 3 : 2));
  if (kind == 0) {
    const int n = 1 + int(rng() % 8);
    for (int k = 0; k < n && !s.empty(); ++k) s[rng() % s.size()] = char(rng() % 256);
  } else if (kind == 1) {
    s.resize(rng() % (s.size() + 1));
  } else {
    static const char* values[] = {"nan", "inf", "-inf", "-1", "0", "1e308", "-1e308", "4294967296",
                                   "1e-300", "99999999999999999999", "0.5.5", "\"x\"", "[]"};
    std::vector<std::pair<std::size_t, std::size_t>> numbers;
    const std::regex number(R"([-+]?[0-9]+(\.[0-9]+)?(e[-+]?[0-9]+)?)");
    for (auto it = std::sregex_iterator(s.begin(), s.end(), number); it != std::sregex_iterator(); ++it)
      numbers.push_back({std::size_t(it->position()), std::size_t(it->length())});
    if (numbers.empty()) return s;
    const auto [at, length] = numbers[rng() % numbers.size()];
    s.replace(at, length, values[rng() % std::size(values)]);
  }
  return s;
}

struct FuzzTally {
  int tried = 0;
  int refused = 0;  // exit 2 or 3
  int failed = 0;   // exit 1
  int done = 0;     // exit 0
};

FuzzTally fuzz_every_kind(const char* folder, int cases_per_kind, std::uint64_t seed) {
  const fs::path dir = plowshare::test::fresh_folder(folder);
  const std::vector<InputKind> kinds = {
      {"m.stl", tetrahedron_stl(), false, {"inspect", "m.stl"}},
      {"m.ply", tetrahedron_ply(false), true, {"inspect", "m.ply"}},
      {"b.ply", tetrahedron_ply(true), false, {"inspect", "b.ply"}},
      {"m.obj", kObj, true, {"inspect", "m.obj"}},
      {"study.toml", kStudy, true, {"study.toml", "--designs-only", "--out", "study-out"}},
      {"scenario.toml", plowshare::test::drop_scenario_toml("0.005"), true, {"dem", "scenario.toml", "--out", "scenario.h5"}},
  };
  FuzzTally tally;
  std::mt19937_64 rng(seed);
  CommandLimits limits;
  limits.wall_s = 30.0;
  for (const auto& kind : kinds) {
    for (int c = 0; c < cases_per_kind; ++c) {
      const std::string input = mutate(kind.text, kind.is_text, rng);
      std::ofstream(dir / kind.file, std::ios::binary | std::ios::trunc) << input;
      const CommandOutcome o = run_design_study(kind.args, dir, limits);
      ++tally.tried;
      const std::string replay = std::string(kind.file) + " case " + std::to_string(c) + " (seed " +
                                 std::to_string(seed) + "), input kept in " + (dir / kind.file).string();
      EXPECT_FALSE(o.hung) << replay;
      EXPECT_TRUE(o.exited) << replay << ": signal " << o.signal << "\n" << o.err;
      EXPECT_TRUE(o.exit_code >= 0 && o.exit_code <= 3) << replay << ": exit " << o.exit_code << "\n" << o.err;
      if (o.exit_code != 0) EXPECT_FALSE(o.err.empty()) << replay << ": exit " << o.exit_code << " with nothing said";
      if (::testing::Test::HasFailure()) return tally;  // keep the failing input for a replay
      if (o.exit_code == 0) ++tally.done;
      else if (o.exit_code == 1) ++tally.failed;
      else ++tally.refused;
    }
  }
  return tally;
}

}  // namespace

TEST(FuzzInput, AFixedSetOfMutatedFilesEndsCleanly) {
  const FuzzTally t = fuzz_every_kind("plowshare-fuzz", 6, 20261222);
  std::cout << "fuzz: " << t.tried << " inputs, " << t.done << " done, " << t.refused << " refused, " << t.failed
            << " failed cleanly\n";
  EXPECT_EQ(t.tried, 36);
  EXPECT_GT(t.refused, 0);  // the mutations reach the checks
}

TEST(FuzzInputSlow, ALargerSetOfMutatedFilesEndsCleanly) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const FuzzTally t = fuzz_every_kind("plowshare-fuzz-slow", 30, seed);
    std::cout << "fuzz seed " << seed << ": " << t.tried << " inputs, " << t.done << " done, " << t.refused
              << " refused, " << t.failed << " failed cleanly\n";
    if (::testing::Test::HasFailure()) return;
  }
}
