#pragma once
// A bed of spheres as a LAMMPS data file of atom_style granular (atoms with diameter and
// density, then velocities and spins), so that LIGGGHTS can time the same bed as this engine.
#include <fstream>
#include <string>

#include "dem/ParticleStore.h"

namespace plowshare::bench {

// Returns false when the file cannot be written. The box must hold every centre: the peer decks
// run with fixed boundaries, which drop atoms outside it.
inline bool write_lammps_bed(const std::string& path, const std::string& title,
                             const dem::ParticleStore& p, double density_kg_m3, const dem::Vec3& lo_m,
                             const dem::Vec3& hi_m) {
  std::ofstream out(path);
  out.precision(17);
  out << title << "\n\n" << p.size() << " atoms\n2 atom types\n\n"
      << lo_m.x << " " << hi_m.x << " xlo xhi\n"
      << lo_m.y << " " << hi_m.y << " ylo yhi\n"
      << lo_m.z << " " << hi_m.z << " zlo zhi\n\nAtoms\n\n";
  for (std::size_t i = 0; i < p.size(); ++i)
    out << i + 1 << " 1 " << 2 * p.radius[i] << " " << density_kg_m3 << " " << p.position[i].x
        << " " << p.position[i].y << " " << p.position[i].z << "\n";
  out << "\nVelocities\n\n";
  for (std::size_t i = 0; i < p.size(); ++i)
    out << i + 1 << " " << p.velocity[i].x << " " << p.velocity[i].y << " " << p.velocity[i].z
        << " " << p.omega[i].x << " " << p.omega[i].y << " " << p.omega[i].z << "\n";
  out.close();
  return bool(out);
}

}  // namespace plowshare::bench
