// The mesh screen: which spheres a mesh can reach before it is screened again. Most spheres in a
// blade's bounding ball are far from its surface, and without the screen each of them paid a
// grid query every step (in the plowshare cell the grid query and its cell range were a tenth of
// a step at 2 mm). Since the neighbour list bounds how far a sphere moves between rebuilds, a
// screen at each rebuild, repeated when a moving mesh has shifted by a skin, finds the same
// contacts as the search of every sphere in the ball.
#include <algorithm>
#include <cmath>

#include "dem/Simulation.h"

namespace plowshare::dem {

std::size_t Simulation::spheres_near_meshes() const {
  return std::size_t(std::count_if(mesh_near_.begin(), mesh_near_.end(), [](std::uint8_t b) { return b != 0; }));
}

void Simulation::screen_all_meshes() {
  mesh_screen_pose_.assign(meshes_.size(), {});
  // With more meshes than bits every sphere is searched, as without the screen.
  const bool screened = meshes_.size() <= kScreenedMeshes;
  mesh_near_.assign(particles_.size(), screened ? 0 : 0xFF);
  if (!screened) return;
  for (std::size_t m = 0; m < meshes_.size(); ++m) screen_mesh(m);
}

void Simulation::screen_shifted_meshes() {
  if (meshes_.size() > kScreenedMeshes) return;
  if (mesh_near_.size() != particles_.size() || mesh_screen_pose_.size() != meshes_.size()) {
    // Every change of the particles asks for a rebuild, which screens; this is a safety net.
    screen_all_meshes();
    return;
  }
  for (std::size_t m = 0; m < meshes_.size(); ++m)
    if (!mesh_screen_pose_[m].valid || mesh_shift_bound_m(m) > skin_m_) screen_mesh(m);
}

// An upper bound on how far a world point near mesh m has moved in the mesh's rest frame since
// its screen. With x_rest = c + R^T (x - w) (rest centre c, world centre w), a fixed world point
// x moves by at most |dc| + |dw| + ||R - R0|| |x - w0|; the Frobenius norm bounds the matrix
// norm. A sphere that may touch the mesh now lies within the bounding ball's radius plus its own
// of the ball's centre, which is |b - c| from w, and it lay within a skin of where it is now at
// the screen; that bounds |x - w0|.
double Simulation::mesh_shift_bound_m(std::size_t m) const {
  if (!mesh_moving_[m]) return 0.0;
  const MeshScreenPose& then = mesh_screen_pose_[m];
  const Rotation& now = mesh_rotation_[m];
  const double rotation_change = std::sqrt(norm2(now.row0 - then.rotation.row0) +
                                           norm2(now.row1 - then.rotation.row1) +
                                           norm2(now.row2 - then.rotation.row2));
  const double world_shift = norm(mesh_world_centre_[m] - then.world_centre);
  const double rest_shift = norm(mesh_rest_centre_[m] - then.rest_centre);
  const MeshWallGeometry& mesh = meshes_[m];
  // The largest radius of the last rebuild, which every change of the particles asks for:
  // set-up code may grow a radius through mutable_particles() without raising max_radius_m_.
  const double lever = norm(mesh.bounding_centre_m() - mesh_rest_centre_[m]) + rest_shift +
                       mesh.bounding_radius_m() + neighbors_.max_radius_m() + skin_m_ + world_shift;
  return rest_shift + world_shift + rotation_change * lever;
}

void Simulation::screen_mesh(std::size_t m) {
  const ParticleStore& p = particles_;
  const bool moving = mesh_moving_[m];
  const Rotation rotation = mesh_rotation_[m];
  const Vec3 rest_centre = mesh_rest_centre_[m];
  const Vec3 world_centre = mesh_world_centre_[m];
  mesh_screen_pose_[m] = {rotation, rest_centre, world_centre, true};
  // A skin for the sphere and one for the mesh; the millionth covers the roundings of the
  // frame change and of the shift bound, which are some 1e-16 of the coordinates.
  const double margin = 2.0 * skin_m_ * (1.0 + 1e-6);
  const MeshWallGeometry& mesh = meshes_[m];
  const std::uint8_t bit = std::uint8_t(1u << m);
  const long long n = (long long)p.size();
#pragma omp parallel for schedule(static) num_threads(active_threads_)
  for (long long ii = 0; ii < n; ++ii) {
    const std::size_t i = std::size_t(ii);
    const Vec3 x = p.position[i];
    const double reach = p.radius[i] + margin;
    bool near = false;
    if (may_touch_mesh(m, x, reach)) {
      const Vec3 x_rest = moving ? rest_centre + rotation.apply_inverse(x - world_centre) : x;
      near = mesh.within_reach(x_rest, reach);
    }
    mesh_near_[i] = near ? std::uint8_t(mesh_near_[i] | bit) : std::uint8_t(mesh_near_[i] & ~bit);
  }
  ++mesh_screens_;
}

}  // namespace plowshare::dem
