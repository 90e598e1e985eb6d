#include "geometry/MeshIO.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "CheckedFileSystem.h"
#include "MeshRepair.h"
#include "PlyPatchFile.h"
#include "geometry/GeometryError.h"
#include "geometry/MeshCheck.h"

namespace plowshare::geometry {
namespace {

namespace fs = std::filesystem;

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// One assimp mesh per patch, each with a material named after the patch: OBJ keeps the
// labels as materials, STL simply concatenates the meshes. For STL every face gets its own
// three vertices carrying the face normal: assimp's STL writer averages vertex normals into
// the facet normal, and shared vertices would give smoothed, wrong facet normals.
std::unique_ptr<aiScene> to_scene(const TriangleMesh& mesh, bool facet_normals) {
  auto scene = std::make_unique<aiScene>();
  const std::size_t patches = mesh.is_labelled() ? mesh.patch_names.size() : 1;
  std::vector<std::vector<std::size_t>> faces_of(patches);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    faces_of[mesh.is_labelled() ? mesh.face_patch[f] : 0].push_back(f);
  }
  std::vector<std::size_t> used;
  for (std::size_t p = 0; p < patches; ++p) {
    if (!faces_of[p].empty()) used.push_back(p);
  }
  scene->mRootNode = new aiNode("plowshare");
  scene->mNumMaterials = static_cast<unsigned>(used.size());
  scene->mMaterials = new aiMaterial*[used.size()];
  scene->mNumMeshes = static_cast<unsigned>(used.size());
  scene->mMeshes = new aiMesh*[used.size()];
  scene->mRootNode->mNumMeshes = static_cast<unsigned>(used.size());
  scene->mRootNode->mMeshes = new unsigned[used.size()];
  for (std::size_t k = 0; k < used.size(); ++k) {
    const std::size_t p = used[k];
    auto* material = new aiMaterial();
    const aiString name(mesh.is_labelled() ? mesh.patch_names[p] : std::string("surface"));
    material->AddProperty(&name, AI_MATKEY_NAME);
    scene->mMaterials[k] = material;

    auto* part = new aiMesh();
    part->mMaterialIndex = static_cast<unsigned>(k);
    part->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    const auto& faces = faces_of[p];
    if (facet_normals) {
      part->mNumVertices = static_cast<unsigned>(3 * faces.size());
      part->mVertices = new aiVector3D[3 * faces.size()];
      part->mNormals = new aiVector3D[3 * faces.size()];
      part->mNumFaces = static_cast<unsigned>(faces.size());
      part->mFaces = new aiFace[faces.size()];
      for (std::size_t i = 0; i < faces.size(); ++i) {
        const auto& t = mesh.triangles[faces[i]];
        const Vec3 n = cross(mesh.vertices[t[1]] - mesh.vertices[t[0]],
                             mesh.vertices[t[2]] - mesh.vertices[t[0]]);
        const double len = norm(n);
        const Vec3 u = len > 0.0 ? n / len : Vec3{};
        auto& face = part->mFaces[i];
        face.mNumIndices = 3;
        face.mIndices = new unsigned[3];
        for (int c = 0; c < 3; ++c) {
          const auto& v = mesh.vertices[t[c]];
          const unsigned slot = static_cast<unsigned>(3 * i + c);
          part->mVertices[slot] = aiVector3D(static_cast<ai_real>(v.x), static_cast<ai_real>(v.y),
                                          static_cast<ai_real>(v.z));
          part->mNormals[slot] = aiVector3D(static_cast<ai_real>(u.x), static_cast<ai_real>(u.y),
                                         static_cast<ai_real>(u.z));
          face.mIndices[c] = slot;
        }
      }
      scene->mMeshes[k] = part;
      scene->mRootNode->mMeshes[k] = static_cast<unsigned>(k);
      continue;
    }
    std::vector<std::int64_t> local(mesh.vertices.size(), -1);
    std::vector<std::uint32_t> globals;
    for (auto f : faces) {
      for (auto v : mesh.triangles[f]) {
        if (local[v] < 0) {
          local[v] = static_cast<std::int64_t>(globals.size());
          globals.push_back(v);
        }
      }
    }
    part->mNumVertices = static_cast<unsigned>(globals.size());
    part->mVertices = new aiVector3D[globals.size()];
    for (std::size_t i = 0; i < globals.size(); ++i) {
      const auto& v = mesh.vertices[globals[i]];
      part->mVertices[i] = aiVector3D(static_cast<ai_real>(v.x), static_cast<ai_real>(v.y),
                                      static_cast<ai_real>(v.z));
    }
    part->mNumFaces = static_cast<unsigned>(faces.size());
    part->mFaces = new aiFace[faces.size()];
    for (std::size_t i = 0; i < faces.size(); ++i) {
      auto& face = part->mFaces[i];
      face.mNumIndices = 3;
      face.mIndices = new unsigned[3];
      for (int c = 0; c < 3; ++c) {
        face.mIndices[c] = static_cast<unsigned>(local[mesh.triangles[faces[i]][c]]);
      }
    }
    scene->mMeshes[k] = part;
    scene->mRootNode->mMeshes[k] = static_cast<unsigned>(k);
  }
  return scene;
}

void export_with_assimp(const TriangleMesh& mesh, const fs::path& path, const char* format_id) {
  const std::string id = format_id;
  auto scene = to_scene(mesh, id == "stl" || id == "stlb");
  Assimp::Exporter exporter;
  auto* files = new detail::CheckedFileSystem();  // owned by the exporter
  exporter.SetIOHandler(files);
  if (exporter.Export(scene.get(), format_id, path.string()) != aiReturn_SUCCESS) {
    throw GeometryError(path.string() + ": writing failed: " + exporter.GetErrorString());
  }
  if (!files->failure().empty()) throw GeometryError("writing failed: " + files->failure());
}

TriangleMesh import_with_assimp(const fs::path& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!scene) {
    throw GeometryError(path.string() + ": cannot be read as a mesh: " +
                        importer.GetErrorString());
  }
  TriangleMesh mesh;
  const bool obj = lower_extension(path) == ".obj";
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    if (!(part->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    std::string label = "unlabelled";
    if (obj && part->mMaterialIndex < scene->mNumMaterials) {
      aiString name;
      if (scene->mMaterials[part->mMaterialIndex]->Get(AI_MATKEY_NAME, name) == AI_SUCCESS &&
          name.length > 0 && std::string(name.C_Str()) != AI_DEFAULT_MATERIAL_NAME) {
        label = name.C_Str();
      }
    }
    const auto id = mesh.patch_index(label);
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const auto& p = part->mVertices[v];
      mesh.vertices.push_back({p.x, p.y, p.z});
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.push_back(
          {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
      mesh.face_patch.push_back(id);
    }
  }
  if (mesh.patch_names.size() == 1 && mesh.patch_names.front() == "unlabelled") {
    mesh.patch_names.clear();
    mesh.face_patch.clear();
  }
  return mesh;
}

// Writes beside the target and renames into place: a reader never sees a partial file.
template <typename Writer>
void write_atomically(const fs::path& path, Writer&& write) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  fs::create_directories(dir);
  const fs::path staging = dir / (".staging-" + path.filename().string());
  fs::remove_all(staging);
  fs::create_directories(staging);
  try {
    write(staging / path.filename());
    for (const auto& entry : fs::directory_iterator(staging)) {
      fs::rename(entry.path(), dir / entry.path().filename());
    }
  } catch (...) {
    fs::remove_all(staging);
    throw;
  }
  fs::remove_all(staging);
}

}  // namespace

MeshFormat mesh_format_for(const fs::path& path, bool prefer_ascii) {
  const auto ext = lower_extension(path);
  if (ext == ".stl") return prefer_ascii ? MeshFormat::stl_ascii : MeshFormat::stl_binary;
  if (ext == ".obj") return MeshFormat::obj;
  if (ext == ".ply") return prefer_ascii ? MeshFormat::ply_ascii : MeshFormat::ply_binary;
  throw GeometryError(path.string() + ": unknown mesh extension '" + ext +
                      "'; expected .stl, .obj or .ply");
}

void write_mesh(const TriangleMesh& mesh, const fs::path& path, MeshFormat format) {
  write_atomically(path, [&](const fs::path& staged) {
    switch (format) {
      case MeshFormat::stl_binary:
        export_with_assimp(mesh, staged, "stlb");
        break;
      case MeshFormat::stl_ascii:
        export_with_assimp(mesh, staged, "stl");
        break;
      case MeshFormat::obj:
        export_with_assimp(mesh, staged, "obj");
        break;
      case MeshFormat::ply_ascii:
        detail::write_patch_ply(mesh, staged, false);
        break;
      case MeshFormat::ply_binary:
        detail::write_patch_ply(mesh, staged, true);
        break;
    }
  });
}

void write_mesh(const TriangleMesh& mesh, const fs::path& path) {
  write_mesh(mesh, path, mesh_format_for(path));
}

namespace {

// A vertex a reader let through that no solid of metres can have: every later step (repair,
// checks, the engine) needs finite coordinates of a sane size.
void refuse_impossible_vertices(const TriangleMesh& soup, const fs::path& path) {
  constexpr double kLargestCoordinate_m = 1e6;
  for (std::size_t k = 0; k < soup.vertices.size(); ++k) {
    const Vec3& v = soup.vertices[k];
    const bool finite = std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
    if (finite && std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)}) <= kLargestCoordinate_m) continue;
    std::ostringstream s;
    s << path.string() << ": vertex " << k << " is (" << v.x << ", " << v.y << ", " << v.z << "): "
      << (finite ? "a coordinate beyond +-1e6" : "not a finite number")
      << "; expected finite coordinates in metres, each within +-1e6";
    throw GeometryError(s.str());
  }
}

}  // namespace

LoadedMesh read_mesh(const fs::path& path) {
  if (!fs::exists(path)) throw GeometryError(path.string() + ": no such file");
  mesh_format_for(path);  // refuses unknown extensions with a clear message
  LoadedMesh loaded;
  const bool ply = lower_extension(path) == ".ply";
  // Assimp's PLY reader does not return from a header cut short: such a file is refused here.
  if (ply) detail::require_complete_ply_header(path);
  const TriangleMesh soup = ply && detail::is_patch_ply(path) ? detail::read_patch_ply(path) : import_with_assimp(path);
  refuse_impossible_vertices(soup, path);
  loaded.mesh = detail::repair_triangle_soup(soup, path.string(), loaded.repairs);
  const MeshCheckReport report = check_mesh(loaded.mesh);
  if (!report.two_manifold()) {
    throw GeometryError(path.string() + ": " + report.problems.front());
  }
  if (report.self_intersecting_pairs > 0 || report.degenerate_faces > 0) {
    for (const auto& p : report.problems) loaded.warnings.push_back(p);
  }
  return loaded;
}

}  // namespace plowshare::geometry
