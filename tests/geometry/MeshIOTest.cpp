// Files for CAD: written atomically, read back with the same metrics, repaired where possible
// and refused, with the file and the place named, where not.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "geometry/GeometryError.h"
#include "geometry/MeshCheck.h"
#include "geometry/MeshIO.h"
#include "geometry/MeshMetrics.h"
#include "geometry/Placement.h"
#include "geometry/PlowshareBuilder.h"
#include "geometry/Primitives.h"

using namespace plowshare::geometry;
namespace fs = std::filesystem;

namespace {
// One folder per test: ctest runs tests in parallel processes.
fs::path scratch(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string test = std::string(info->test_suite_name()) + "." + info->name();
  for (auto& c : test) {
    if (c == '/') c = '_';
  }
  const fs::path dir = fs::temp_directory_path() / "plowshare-geometry-tests" / test;
  fs::create_directories(dir);
  return dir / name;
}

void expect_same_metrics(const MeshMetrics& a, const MeshMetrics& b, double rel) {
  EXPECT_NEAR(a.total_area_m2 / b.total_area_m2, 1.0, rel);
  EXPECT_NEAR(a.volume_m3 / b.volume_m3, 1.0, rel);
  EXPECT_NEAR(a.axial_width_m / b.axial_width_m, 1.0, rel);
  EXPECT_NEAR(a.radial_max_m / b.radial_max_m, 1.0, rel);
}

std::string read_error(const fs::path& path) {
  try {
    read_mesh(path);
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

class MeshRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(MeshRoundTrip, WriteReadGivesSameMetricsAndValidSolid) {
  const TriangleMesh mesh = build_plowshare(preset_parameters("variant1"));
  const fs::path path = scratch(std::string("variant1_roundtrip") + GetParam());
  const bool ascii = std::string(GetParam()).find("ascii") != std::string::npos;
  const fs::path file = path.string() + (std::string(GetParam()).find("stl") != std::string::npos ? ".stl"
                                        : std::string(GetParam()).find("obj") != std::string::npos ? ".obj"
                                                                                                   : ".ply");
  write_mesh(mesh, file, mesh_format_for(file, ascii));
  const LoadedMesh loaded = read_mesh(file);
  EXPECT_TRUE(check_mesh(loaded.mesh).valid_solid());
  EXPECT_EQ(loaded.mesh.triangles.size(), mesh.triangles.size());
  // STL and OBJ store 32-bit floats: 1e-6 relative.
  expect_same_metrics(compute_mesh_metrics(loaded.mesh), compute_mesh_metrics(mesh), 1e-5);
  for (const auto& entry : fs::directory_iterator(file.parent_path())) {
    EXPECT_EQ(entry.path().filename().string().find(".staging-"), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, MeshRoundTrip,
                         ::testing::Values("_stl_binary", "_stl_ascii", "_obj", "_ply_binary",
                                           "_ply_ascii"));

TEST(MeshFiles, PatchLabelsSurvivePlyExactlyAndObjThroughMaterials) {
  const TriangleMesh mesh = build_plowshare(preset_parameters("variant2"));
  const MeshMetrics original = compute_mesh_metrics(mesh);
  for (const char* name : {"labels.ply", "labels.obj"}) {
    const fs::path file = scratch(name);
    write_mesh(mesh, file);
    const MeshMetrics back = compute_mesh_metrics(read_mesh(file).mesh);
    EXPECT_EQ(back.working_area_basis, "patch labels") << name;
    EXPECT_NEAR(back.working_area_m2 / original.working_area_m2, 1.0, 1e-5) << name;
    for (const auto& p : original.patch_areas) {
      double area = -1.0;
      for (const auto& q : back.patch_areas) {
        if (q.name == p.name) area = q.area_m2;
      }
      EXPECT_NEAR(area, p.area_m2, 1e-5 * p.area_m2 + 1e-12) << name << " " << p.name;
    }
  }
}

TEST(MeshFiles, FlippedAndSplitFacesAreRepaired) {
  TriangleMesh box = make_box_mesh({0.1, 0.2, 0.3}, {0.2, 0.1, 0.05}, 0.05);
  for (std::size_t f = 0; f < box.triangles.size(); f += 3) std::swap(box.triangles[f][1], box.triangles[f][2]);
  const fs::path file = scratch("flipped.stl");
  write_mesh(box, file, MeshFormat::stl_ascii);
  const LoadedMesh loaded = read_mesh(file);
  EXPECT_TRUE(check_mesh(loaded.mesh).valid_solid());
  EXPECT_NEAR(compute_mesh_metrics(loaded.mesh).volume_m3, 0.2 * 0.1 * 0.05, 1e-9);
  bool merged = false;
  for (const auto& r : loaded.repairs) merged |= r.find("merged") != std::string::npos;
  EXPECT_TRUE(merged);
}

TEST(MeshFiles, OpenStlIsRefusedSayingWhereAndWhy) {
  TriangleMesh box = make_box_mesh({0, 0, 0}, {1, 1, 1}, 0.5);
  box.triangles.resize(box.triangles.size() - 2);
  box.face_patch.resize(box.triangles.size());
  const fs::path file = scratch("open_box.stl");
  write_mesh(box, file);
  const std::string msg = read_error(file);
  EXPECT_NE(msg.find("open_box.stl"), std::string::npos) << msg;
  EXPECT_NE(msg.find("open:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("border edges"), std::string::npos) << msg;
  EXPECT_NE(msg.find(") m"), std::string::npos) << msg;  // a place is named
}

TEST(MeshFiles, NonManifoldStlIsRefused) {
  // Two cubes sharing only an edge.
  TriangleMesh two = make_box_mesh({0, 0, 0}, {1, 1, 1}, 1.0);
  two.append(make_box_mesh({1, 1, 0}, {1, 1, 1}, 1.0));
  const fs::path file = scratch("edge_sharing.stl");
  write_mesh(two, file);
  const std::string msg = read_error(file);
  EXPECT_NE(msg.find("non-manifold"), std::string::npos) << msg;
}

TEST(MeshFiles, GarbageAndMissingFilesAreRefusedClearly) {
  const fs::path garbage = scratch("garbage.stl");
  std::ofstream(garbage) << "this is not an stl file\n";
  EXPECT_NE(read_error(garbage).find("garbage.stl"), std::string::npos);
  EXPECT_NE(read_error(scratch("missing.stl")).find("no such file"), std::string::npos);
  fs::remove(scratch("mesh.step"));
  EXPECT_NE(read_error(scratch("mesh.step")).find("no such file"), std::string::npos);
  std::ofstream(scratch("mesh.step")) << "x";
  EXPECT_NE(read_error(scratch("mesh.step")).find("expected .stl, .obj or .ply"), std::string::npos);
}

TEST(Placement, NinetyDegreesPutsTheRodDownAndMovesAlongTheAxis) {
  const TriangleMesh mesh = build_plowshare(preset_parameters("original"));
  const TriangleMesh placed = place_on_shaft(mesh, 90.0, 0.2);
  const MeshMetrics m = compute_mesh_metrics(placed);
  EXPECT_NEAR(m.centroid_m.y, 0.2 + compute_mesh_metrics(mesh).centroid_m.y, 1e-9);
  EXPECT_LT(m.centroid_m.z, -0.1);  // the blade hangs below the shaft
  EXPECT_NEAR(std::abs(m.centroid_m.x), std::abs(compute_mesh_metrics(mesh).centroid_m.z), 1e-9);
  EXPECT_NEAR(m.radial_max_m, compute_mesh_metrics(mesh).radial_max_m, 1e-12);
  EXPECT_TRUE(check_mesh(placed).valid_solid());
}

TEST(MeshFiles, BinaryStlFacetNormalsAreTheFaceNormals) {
  // CAD programs and slicers trust the stored facet normal; a smoothed one misleads them.
  const TriangleMesh mesh = build_plowshare(preset_parameters("variant1"));
  const fs::path file = scratch("normals.stl");
  write_mesh(mesh, file);
  std::ifstream in(file, std::ios::binary);
  char header[80];
  in.read(header, 80);
  std::uint32_t count = 0;
  in.read(reinterpret_cast<char*>(&count), 4);
  ASSERT_EQ(count, mesh.triangles.size());
  std::size_t checked = 0;
  for (std::uint32_t f = 0; f < count; ++f) {
    float v[12];
    std::uint16_t attribute = 0;
    in.read(reinterpret_cast<char*>(v), sizeof v);
    in.read(reinterpret_cast<char*>(&attribute), 2);
    const Vec3 a{v[3], v[4], v[5]}, b{v[6], v[7], v[8]}, c{v[9], v[10], v[11]};
    const Vec3 n = cross(b - a, c - a);
    if (norm(n) < 1e-8) continue;  // slivers: float32 corners cannot define a normal
    EXPECT_GT(dot(normalized(n), Vec3{v[0], v[1], v[2]}), 0.999) << "facet " << f;
    ++checked;
  }
  EXPECT_GT(checked, count * 9 / 10);
}
