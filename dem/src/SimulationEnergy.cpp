#include <cmath>

#include "dem/Simulation.h"

namespace plowshare::dem {

// Serial, fixed-order sums: energies are diagnostics and must be reproducible.
EnergyReport Simulation::energies() const {
  EnergyReport e;
  const ParticleStore& p = particles_;
  const Vec3 g = settings_.gravity_m_s2;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] >= 0) continue;  // clump members: counted with their body
    e.translational_j += 0.5 * p.mass[i] * norm2(p.velocity[i]);
    e.rotational_j += 0.5 / p.inv_inertia[i] * norm2(p.omega[i]);
    e.gravitational_j -= p.mass[i] * dot(g, p.position[i]);
  }
  const BodyStore& b = bodies_;
  for (std::size_t k = 0; k < b.size(); ++k) {
    e.translational_j += 0.5 * b.mass[k] * norm2(b.velocity[k]);
    const Vec3 pi = b.body_momentum[k], inertia = b.principal_inertia[k];
    e.rotational_j += 0.5 * (pi.x * pi.x / inertia.x + pi.y * pi.y / inertia.y + pi.z * pi.z / inertia.z);
    e.gravitational_j -= b.mass[k] * dot(g, b.position[k]);
  }
  if (settings_.models.normal == NormalModel::none) return e;
  // Hertz potential: integral of (4/3) E* sqrt(R*) d^{3/2} = (8/15) E* sqrt(R*) d^{5/2}.
  auto hertz = [](double e_star, double r_star, double overlap) {
    return 8.0 / 15.0 * e_star * std::sqrt(r_star) * std::pow(overlap, 2.5);
  };
  const auto& rows = neighbors_.row_start();
  const auto& partner = neighbors_.partner();
  if (rows.size() == p.size() + 1) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (std::uint32_t k = rows[i]; k < rows[i + 1]; ++k) {
        const std::uint32_t j = partner[k];
        const double rsum = p.radius[i] + p.radius[j];
        const double dist = norm(p.position[j] - p.position[i]);
        if (dist >= rsum) continue;
        const auto& c = materials_.particle_pair(p.material[i], p.material[j]);
        e.elastic_j += hertz(c.effective_youngs_pa, p.radius[i] * p.radius[j] / rsum, rsum - dist);
      }
    }
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (const WallFace& face : faces_) {
      const std::uint32_t w = face.wall;
      if (!wall_enabled_[w]) continue;
      const bool moving = settings_.walls[w].rotation.has_value();
      const Vec3 o = wall_origin_[w];
      const Vec3 x = moving ? o + wall_rotation_[w].apply_inverse(p.position[i] - o) : p.position[i];
      FaceDistance fd;
      if (!face_distance(face, x, fd)) continue;
      const double r = p.radius[i];
      if (fd.distance_m >= r || fd.distance_m <= -r) continue;
      const auto& c = materials_.wall_pair(p.material[i], settings_.walls[w].material);
      e.elastic_j += hertz(c.effective_youngs_pa, r, r - fd.distance_m);
    }
  }
  // Mesh walls: the same filtered contacts the force loop uses.
  std::vector<std::uint32_t> query;
  std::vector<MeshContactCandidate> candidates(32);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t m = 0; m < meshes_.size(); ++m) {
      if (!may_touch_mesh(m, p.position[i], p.radius[i])) continue;
      const Vec3 o = mesh_world_centre_[m];
      const Vec3 x = mesh_moving_[m] ? mesh_rest_centre_[m] + mesh_rotation_[m].apply_inverse(p.position[i] - o)
                                     : p.position[i];
      const std::size_t found = meshes_[m].sphere_contacts(x, p.radius[i], candidates, query);
      if (found > candidates.size()) continue;
      const auto& c = materials_.wall_pair(p.material[i], settings_.meshes[m].material);
      for (std::size_t k = 0; k < found; ++k) {
        e.elastic_j += hertz(c.effective_youngs_pa, p.radius[i], p.radius[i] - candidates[k].distance_m);
      }
    }
  }
  return e;
}

}  // namespace plowshare::dem
