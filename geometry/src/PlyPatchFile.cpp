#include "PlyPatchFile.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "geometry/GeometryError.h"

namespace plowshare::geometry::detail {
namespace {

// The patch property is an unsigned short.
constexpr std::size_t kLargestPatch = 65535;

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& why) {
  throw GeometryError(path.string() + ": " + why);
}

template <typename T>
void put(std::ostream& out, T value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}

template <typename T>
T get(std::istream& in, const std::filesystem::path& path) {
  T value{};
  if (!in.read(reinterpret_cast<char*>(&value), sizeof(T))) fail(path, "truncated PLY body");
  return value;
}

}  // namespace

void write_patch_ply(const TriangleMesh& mesh, const std::filesystem::path& path, bool binary) {
  std::ofstream out(path, std::ios::binary);
  if (!out) fail(path, "cannot open for writing");
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n";
  out << "comment written by plowshare; face property patch indexes the names below\n";
  for (std::size_t i = 0; i < mesh.patch_names.size(); ++i) {
    out << "comment plowshare patch " << i << ' ' << mesh.patch_names[i] << '\n';
  }
  out << "element vertex " << mesh.vertices.size() << '\n'
      << "property double x\nproperty double y\nproperty double z\n"
      << "element face " << mesh.triangles.size() << '\n'
      << "property list uchar uint vertex_indices\nproperty ushort patch\nend_header\n";
  const bool labelled = mesh.is_labelled();
  if (binary) {
    for (const auto& v : mesh.vertices) {
      put(out, v.x);
      put(out, v.y);
      put(out, v.z);
    }
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
      put<std::uint8_t>(out, 3);
      for (auto i : mesh.triangles[f]) put<std::uint32_t>(out, i);
      put<std::uint16_t>(out, labelled ? mesh.face_patch[f] : 0);
    }
  } else {
    out.precision(17);
    for (const auto& v : mesh.vertices) out << v.x << ' ' << v.y << ' ' << v.z << '\n';
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
      const auto& t = mesh.triangles[f];
      out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << ' '
          << (labelled ? mesh.face_patch[f] : 0) << '\n';
    }
  }
  errno = 0;
  out.close();  // the last buffer's write fails here when the disk is full
  if (!out) fail(path, std::string("writing failed: ") + (errno ? std::strerror(errno) : "the stream failed"));
}

void require_complete_ply_header(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  // Our own writer puts one comment line per patch in the header: 4 MB holds 65 536 of them.
  std::string head(std::size_t(4) << 20, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  if (head.rfind("ply", 0) != 0) fail(path, "not a PLY file: it does not start with 'ply'");
  if (head.find("\nend_header") == std::string::npos)
    fail(path, "PLY header has no end_header line in its first 4 MB: cut short or not a PLY file");
}

bool is_patch_ply(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line != "ply") return false;
  while (std::getline(in, line) && line != "end_header") {
    if (line == "property ushort patch") return true;
  }
  return false;
}

TriangleMesh read_patch_ply(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open");
  std::string line;
  bool binary = false;
  std::size_t vertex_count = 0, face_count = 0;
  TriangleMesh mesh;
  std::getline(in, line);
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "format") {
      std::string kind;
      words >> kind;
      if (kind != "ascii" && kind != "binary_little_endian") {
        fail(path, "PLY format '" + kind + "' not supported; expected ascii or binary_little_endian");
      }
      binary = kind == "binary_little_endian";
    } else if (key == "comment") {
      std::string tag, what;
      std::size_t id = 0;
      std::string name;
      if (words >> tag >> what >> id >> name && tag == "plowshare" && what == "patch") {
        if (id > kLargestPatch) fail(path, "patch comment names patch " + std::to_string(id) + "; patches are 0 to 65535");
        if (mesh.patch_names.size() <= id) mesh.patch_names.resize(id + 1, "unlabelled");
        mesh.patch_names[id] = name;
      }
    } else if (key == "element") {
      std::string what;
      std::size_t count = 0;
      if (!(words >> what >> count) || (what != "vertex" && what != "face"))
        fail(path, "PLY header line '" + line + "': expected 'element vertex N' or 'element face N'");
      (what == "vertex" ? vertex_count : face_count) = count;
    }
  }
  if (line != "end_header") fail(path, "PLY header has no end_header line");
  // The counts against what the file holds, before anything is sized by them: each vertex and
  // face takes at least this many bytes (binary: 3 doubles; a count byte, 3 indices, a patch;
  // ASCII: "0 0 0\n" and "3 0 0 0 0\n").
  std::error_code size_error;
  const std::uintmax_t size = std::filesystem::file_size(path, size_error);
  const std::streamoff header_end = in.tellg();
  if (size_error || header_end < 0) fail(path, "cannot tell the file's size");
  const std::uintmax_t body = size - std::uintmax_t(header_end);
  const double needed = binary ? 24.0 * double(vertex_count) + 15.0 * double(face_count)
                               : 6.0 * double(vertex_count) + 10.0 * double(face_count);
  if (needed > double(body))
    fail(path, "the header claims " + std::to_string(vertex_count) + " vertices and " + std::to_string(face_count) +
                   " faces, which need at least " + std::to_string(std::uintmax_t(needed)) + " bytes; the file holds " +
                   std::to_string(body) + " after its header");
  mesh.vertices.resize(vertex_count);
  mesh.triangles.resize(face_count);
  mesh.face_patch.resize(face_count);
  for (auto& v : mesh.vertices) {
    if (binary) {
      v = {get<double>(in, path), get<double>(in, path), get<double>(in, path)};
    } else if (!(in >> v.x >> v.y >> v.z)) {
      fail(path, "truncated or malformed vertex list");
    }
  }
  for (std::size_t f = 0; f < face_count; ++f) {
    unsigned count = 0;
    auto& t = mesh.triangles[f];
    unsigned patch = 0;
    if (binary) {
      count = get<std::uint8_t>(in, path);
      if (count != 3) fail(path, "face " + std::to_string(f) + " is not a triangle");
      for (auto& i : t) i = get<std::uint32_t>(in, path);
      patch = get<std::uint16_t>(in, path);
    } else {
      if (!(in >> count) || count != 3) fail(path, "face " + std::to_string(f) + " is not a triangle");
      if (!(in >> t[0] >> t[1] >> t[2] >> patch)) fail(path, "truncated face list");
    }
    for (auto i : t) {
      if (i >= vertex_count) {
        fail(path, "face " + std::to_string(f) + " refers to vertex " + std::to_string(i) +
                       " of " + std::to_string(vertex_count));
      }
    }
    if (patch > kLargestPatch) fail(path, "face " + std::to_string(f) + " names patch " + std::to_string(patch) + "; patches are 0 to 65535");
    if (patch >= mesh.patch_names.size()) mesh.patch_names.resize(patch + 1, "unlabelled");
    mesh.face_patch[f] = static_cast<std::uint16_t>(patch);
  }
  return mesh;
}

}  // namespace plowshare::geometry::detail
