#pragma once
// The PLY layout written by plowshare: double vertices, triangle faces with a ushort "patch"
// face property naming the patch through "comment plowshare patch <id> <name>" header lines.
// Assimp reads PLY geometry but drops custom face properties, so this layout has its own
// reader; other PLY files go through assimp.
#include <filesystem>

#include "geometry/TriangleMesh.h"

namespace plowshare::geometry::detail {

void write_patch_ply(const TriangleMesh& mesh, const std::filesystem::path& path, bool binary);
// True when the file's header is plowshare's layout.
bool is_patch_ply(const std::filesystem::path& path);
TriangleMesh read_patch_ply(const std::filesystem::path& path);

}  // namespace plowshare::geometry::detail
