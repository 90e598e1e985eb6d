#pragma once
// The single-plowshare cell of the paper's section 4, as an engine scenario: a horizontal steel
// drum (axis +y, centred on the blade), one plowshare mesh turning about the shaft axis (ramp
// then constant speed, from rest at t = 0 with its rod along +x), gravity along -z, and the
// powder in an HCP lattice in the upper part of the drum, clear of the blade, from which it
// falls in. The shaft frame is geometry's placement frame, so a design's mesh goes in as built.
//
// Fill: the bulk fill fraction is a fraction of the drum volume at the powder's poured bulk
// solid fraction (PowderMaterial::bulk_solid_fraction), so
//   particle volume = fill_fraction * drum volume * bulk solid fraction,
// or fill_mass_kg / density when a mass is given.
#include <cstdint>
#include <string>
#include <vector>

#include "design/PowderMaterial.h"
#include "design/StudyFile.h"
#include "dem/SimulationSettings.h"
#include "geometry/TriangleMesh.h"

namespace plowshare::design {

struct PlowshareCellInput {
  CellSettings cell;
  FidelitySettings fidelity;
  PowderMaterial material;
  int threads = 0;
};

// Which triangles of the blade push powder to which side, for the lateral force: labelled
// meshes by patch (left_face and lobe_left / right_face and lobe_right), unlabelled (imported)
// meshes by the side of the blade's axial centre their centroid lies on.
struct WingTriangles {
  std::vector<std::uint32_t> left;   // towards -y
  std::vector<std::uint32_t> right;  // towards +y
  std::string basis;                 // "patch labels" or "axial side of the centroid"
};

struct PlowshareCell {
  dem::SimulationSettings settings;
  std::size_t plowshare_mesh = 0;  // index in settings.meshes
  WingTriangles wings;
  dem::Vec3 shaft_axis{0.0, 1.0, 0.0};
  double ramp_end_time_s = 0.0;
  double revolution_period_s = 0.0;
  double fill_mass_kg = 0.0;
  double particle_volume_m3 = 0.0;
  std::size_t lattice_sites = 0;  // free sites the fill was taken from
  std::size_t grains = 0;         // spheres, or clumps for a clumped material
  // The narrowest radial gap between the blade and the drum wall, the axial gap between the
  // blade's ends and each end plate (the blade sits in the drum's middle), and the largest
  // extent of a grain (a sphere's diameter, a clump's bounding diameter).
  double blade_to_drum_gap_m = 0.0;
  double blade_to_end_plate_gap_m = 0.0;
  double grain_extent_m = 0.0;
  // What the user should know before the run: the cell is valid but may not measure what a
  // finer powder would (a grain that cannot pass between the blade and the wall or an end plate).
  std::vector<std::string> warnings;
};

// Throws std::invalid_argument with the study key at fault (cell.*, fidelity.*, material.*)
// when the cell cannot be built: fill larger than the drum holds, a mesh that does not fit
// the drum. Corn starch grains are the paper's eleven-sphere clump with a largest extent of
// twice fidelity.particle_radius_m, on a lattice of their bounding spheres, randomly turned.
PlowshareCell build_plowshare_cell(const geometry::TriangleMesh& blade, const PlowshareCellInput& input);

WingTriangles wing_triangles(const geometry::TriangleMesh& blade);

}  // namespace plowshare::design
