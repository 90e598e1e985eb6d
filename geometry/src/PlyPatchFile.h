#pragma once
// The PLY layout written by plowshare: double vertices, triangle faces with a ushort "patch"
// face property naming the patch through "comment plowshare patch <id> <name>" header lines.
// Assimp reads PLY geometry but drops custom face properties, so this layout has its own
// reader; other PLY files go through assimp.
#include <filesystem>

#include "geometry/TriangleMesh.h"

namespace plowshare::geometry::detail {

void write_patch_ply(const TriangleMesh& mesh, const std::filesystem::path& path, bool binary);
// Throws GeometryError naming the file unless it starts with "ply" and has an end_header line
// within its first 4 MB: any PLY file, before a reader trusts its header.
void require_complete_ply_header(const std::filesystem::path& path);
// True when the file's header is plowshare's layout.
bool is_patch_ply(const std::filesystem::path& path);
TriangleMesh read_patch_ply(const std::filesystem::path& path);

}  // namespace plowshare::geometry::detail
