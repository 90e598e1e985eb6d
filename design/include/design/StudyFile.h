#pragma once
// A design study as written in sweep.toml, resolved: every design expanded (presets with
// overrides, imported meshes, families), every key checked. docs/study-file.md documents the
// keys with their units.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dem/ContactModelSettings.h"
#include "design/ParetoRanking.h"
#include "design/PowderMaterial.h"
#include "geometry/PlowshareParameters.h"

namespace plowshare::design {

// "file:line: key: problem".
struct StudyFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct StudyDesign {
  std::string name;
  bool imported = false;                    // true: mesh_path, false: preset + overrides
  std::string preset;
  std::vector<std::string> overrides;       // "name=value", in order
  geometry::PlowshareParameters parameters; // resolved (presets only)
  std::filesystem::path mesh_path;          // imported, absolute
  std::string origin;                       // "file:line" it came from
};

struct CellSettings {
  double drum_radius_m = 0.25;
  double drum_length_m = 0.40;
  double bulk_fill_fraction = 0.33;  // of the drum volume, at the powder's bulk density
  double fill_mass_kg = 0.0;         // > 0 replaces the fill fraction
  double shaft_acceleration_rad_s2 = 9.4248;
  double shaft_speed_rad_s = 18.8496;
  // The paper gives no steel properties; a real steel. With powders this soft the contact
  // stiffness is the powder's either way (E* = E_p / (1 - nu^2) against a rigid wall).
  double wall_youngs_modulus_pa = 200e9;
};

// The shortest cell run that holds `revolutions` whole revolutions after the ramp (rod-up to
// rod-up; the rod starts along +x and is up at 1.5 pi), plus 2% of a revolution or two output
// intervals, whichever is longer.
double minimum_cell_duration_s(const CellSettings& cell, int revolutions, double output_interval_s = 0.0);

struct FidelitySettings {
  double particle_radius_m = 0.005;
  double duration_s = 4.0;
  int revolutions_averaged = 3;
  double output_interval_s = 0.001;
  double snapshot_interval_s = 0.05;
  // Simulated seconds between checkpoints of the run in flight (0: none); a study started again
  // continues an interrupted run from its last one.
  double checkpoint_interval_s = 0.25;
  // The neighbour list's Verlet skin in sphere radii (a clump's: its largest member's; the
  // engine's own default is half a radius). The blade flings spheres at metres per second, so
  // that at half a radius the list is rebuilt every few steps in the cell; one radius was the
  // fastest of the skins tried (docs/measurements.md).
  double neighbour_skin_radii = 1.0;
  // The sphere-pair law's arithmetic (ContactModelSettings.h): double by default, as every
  // figure of docs/measurements.md. Float is validated against the double law and theory
  // (tests/dem) and speeds up the box bench, but the cell much less: the law is a small part of
  // its step.
  dem::LawPrecision law_precision = dem::LawPrecision::double_precision;
  // A cell whose fill would need more spheres than this is refused before its lattice is
  // built (a clump counts its member spheres): fine grains in a large drum can ask for more
  // memory than the machine has. Not in the run's hash: it changes no result.
  double max_spheres = 2e6;
};

struct PromotionSettings {
  int count = 1;
  std::string criterion = "force_per_moment_at_bottom_1_m";
};

struct StudyFile {
  std::filesystem::path path;
  std::string name;
  std::filesystem::path output_dir;
  int threads = 0;  // 0: all cores
  PowderMaterial material;
  CellSettings cell;
  FidelitySettings fidelity;
  std::vector<StudyDesign> designs;
  std::vector<Objective> objectives;
  std::string sort_by = "force_per_moment_at_bottom_1_m";
  PromotionSettings promotion;
};

// Metric names a study may rank or promote by.
const std::vector<std::string>& rankable_metric_names();

// Reads and validates; throws StudyFileError. A relative output folder or mesh path is taken
// relative to the study file's folder.
StudyFile read_study_file(const std::filesystem::path& path);

}  // namespace plowshare::design
