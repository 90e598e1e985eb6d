#pragma once
// Mesh files for CAD and for users' own designs. Writing: binary STL (default), ASCII STL,
// OBJ (one material per patch, so labels survive) and PLY (face property "patch" plus
// "comment plowshare patch <id> <name>" lines). Every write goes to a temporary file first and
// is renamed into place, so an interrupted run never leaves a half-written mesh.
// Reading: STL, OBJ and PLY; the soup is repaired (duplicate vertices merged, degenerate and
// duplicate faces dropped, orientation made consistent and outward, borders stitched) and a
// mesh that is still open or non-manifold is refused with the file name and the place.
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/TriangleMesh.h"

namespace plowshare::geometry {

enum class MeshFormat { stl_binary, stl_ascii, obj, ply_ascii, ply_binary };

// From the extension: .stl -> binary STL (ascii when prefer_ascii), .obj, .ply -> binary PLY
// (ascii when prefer_ascii). Throws GeometryError for other extensions.
MeshFormat mesh_format_for(const std::filesystem::path& path, bool prefer_ascii = false);

void write_mesh(const TriangleMesh& mesh, const std::filesystem::path& path, MeshFormat format);
void write_mesh(const TriangleMesh& mesh, const std::filesystem::path& path);

struct LoadedMesh {
  TriangleMesh mesh;
  std::vector<std::string> repairs;   // what was repaired, in words
  std::vector<std::string> warnings;  // accepted but worth knowing (self-intersections, ...)
};

// Throws GeometryError naming the file and the problem when the mesh cannot be made a closed
// 2-manifold solid.
LoadedMesh read_mesh(const std::filesystem::path& path);

}  // namespace plowshare::geometry
