#pragma once
// Small inputs that several suites run: a study of the paper's drum at 20 mm grains, a sphere
// dropped on a plane, and the temporary folders they run in.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace plowshare::test {

// A fresh folder of this name (and the process id, so that two build trees testing at once
// stay apart) in the temporary directory.
inline std::filesystem::path fresh_folder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / (name + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Designs in the paper's drum with 20 mm grains (about 420) and a 0.1 s ramp: one revolution
// after the ramp in about a second of compute each. `designs` is the [[design]] tables.
inline std::string small_study_toml(const std::string& name, const std::string& designs) {
  return "\n[study]\nname = \"" + name +
         "\"\noutput_folder = \"results\"\nthreads = 1\n[material]\nlibrary = \"baking_soda\"\n[cell]\n"
         "shaft_acceleration_rad_s2 = 188.5\n[fidelity]\nparticle_radius_m = 0.02\nduration_s = 0.65\n"
         "revolutions_averaged = 1\noutput_interval_s = 0.002\nsnapshot_interval_s = 0.02\n" +
         designs;
}

// One baking-soda sphere (2 mm) just above a floor, for `duration_s`; `output` is the rest of
// the [output] table (sample_every_s is set).
inline std::string drop_scenario_toml(const std::string& duration_s, const std::string& output = "") {
  return "[simulation]\nduration_s = " + duration_s +
         "\ntime_step_s = 1e-5\ngravity_m_s2 = [0.0, 0.0, -9.81]\n[[material]]\nname = \"soda\"\n"
         "youngs_modulus_pa = 5.2e5\ndensity_kg_m3 = 2200\nrestitution = 0.5\nfriction = 0.77\n"
         "rolling_resistance = 0.3\n[[template]]\nname = \"grain\"\nmaterial = \"soda\"\nradius_m = 0.002\n"
         "[[particle]]\ntemplate = \"grain\"\nposition_m = [0.0, 0.0, 0.003]\n[[wall]]\nname = \"floor\"\n"
         "kind = \"plane\"\nmaterial = \"soda\"\npoint_m = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n"
         "[output]\nsample_every_s = 0.001\n" +
         output;
}

}  // namespace plowshare::test
