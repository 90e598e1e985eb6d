// The force map's picture: back faces hidden, colours from the scale, bad meshes refused.
#include <gtest/gtest.h>

#include <stdexcept>

#include "design/report/MeshPicture.h"

using namespace plowshare::design::report;

namespace {

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A closed, outward-oriented unit cube of 12 triangles.
MeshPicture cube() {
  MeshPicture p;
  p.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  p.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                 {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {0, 4, 7}, {0, 7, 3}};
  p.values.assign(12, 1.0);
  return p;
}

}  // namespace

TEST(ReportMeshPicture, OnlyTheFacesTowardsTheViewerAreDrawn) {
  MeshPicture p = cube();
  // Looking along +z at the cube: only the z = 0 face (two triangles) faces the viewer.
  p.views = {{"along +z", {1, 0, 0}, {0, 1, 0}}};
  EXPECT_EQ(count_of(mesh_picture_svg(p), "<polygon"), 2u);
  // From a corner, three faces: six triangles.
  p.views = {{"corner", {0.7071, -0.7071, 0}, {-0.4082, -0.4082, 0.8165}}};
  EXPECT_EQ(count_of(mesh_picture_svg(p), "<polygon"), 6u);
}

TEST(ReportMeshPicture, TheScaleRunsFromDarkToLight) {
  EXPECT_EQ(scale_colour(0.0), "#440154");
  EXPECT_EQ(scale_colour(1.0), "#fde725");
  EXPECT_EQ(scale_colour(2.0), "#fde725");  // clamped
  // The face with the larger value takes the lighter colour.
  MeshPicture p = cube();
  p.views = {{"along +z", {1, 0, 0}, {0, 1, 0}}};
  p.values[0] = 0.0;
  const std::string svg = mesh_picture_svg(p);
  EXPECT_NE(svg.find("fill=\"#440154\""), std::string::npos) << svg;
}

TEST(ReportMeshPicture, ATriangleOfAMissingVertexOrAMissingValueIsRefused) {
  MeshPicture p = cube();
  p.views = {{"v", {1, 0, 0}, {0, 1, 0}}};
  p.values.pop_back();
  EXPECT_THROW(mesh_picture_svg(p), std::invalid_argument);
  p = cube();
  p.triangles[3][1] = 8;
  EXPECT_THROW(mesh_picture_svg(p), std::invalid_argument);
}

TEST(ReportMeshPicture, TriangleAreasAreHalfTheirEdgesCrossProduct) {
  const MeshPicture p = cube();
  const auto areas = triangle_areas_m2(p.vertices, p.triangles);
  ASSERT_EQ(areas.size(), 12u);
  for (double a : areas) EXPECT_DOUBLE_EQ(a, 0.5);
}
