#pragma once
// A triangle mesh drawn flat-shaded in one orthographic view, each triangle coloured by a
// value (the blade's force map) on a perceptually even scale, with its colour bar.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace plowshare::design::report {

using Point3 = std::array<double, 3>;

struct MeshView {
  std::string name;
  Point3 right{1.0, 0.0, 0.0};  // the mesh-frame directions of screen right and screen up;
  Point3 up{0.0, 0.0, 1.0};     // the viewer looks along right x up, into the screen
};

struct MeshPicture {
  std::string title, value_label;
  std::vector<Point3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<double> values;  // one per triangle
  std::vector<MeshView> views;  // side by side
  double view_px = 260.0;
};

// Each triangle's area (triangles name vertices that exist).
std::vector<double> triangle_areas_m2(const std::vector<Point3>& vertices,
                                      const std::vector<std::array<std::uint32_t, 3>>& triangles);

// Colour of a value at fraction f in [0, 1] of the scale (clamped), as "#rrggbb".
std::string scale_colour(double f);

// Throws std::invalid_argument when a triangle names a missing vertex or values and
// triangles differ in count.
std::string mesh_picture_svg(const MeshPicture& picture);

}  // namespace plowshare::design::report
