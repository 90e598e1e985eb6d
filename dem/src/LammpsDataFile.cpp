#include "dem/LammpsDataFile.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace plowshare::dem {
namespace {

std::string trimmed(const std::string& s) {
  const auto hash = s.find('#');
  const std::string t = s.substr(0, hash);
  const auto a = t.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = t.find_last_not_of(" \t\r");
  return t.substr(a, b - a + 1);
}

}  // namespace

Result<LammpsGranularData> read_lammps_granular_data(const std::string& path) {
  using R = Result<LammpsGranularData>;
  std::ifstream in(path);
  if (!in) return R::failure(path + ": cannot open");
  std::string line;
  int line_no = 1;
  std::getline(in, line);  // the first line is a title
  long atoms = -1;
  LammpsGranularData data;
  std::map<long, std::size_t> index_of_id;
  std::vector<long> ids;
  auto fail = [&](const std::string& why) { return R::failure(path + ":" + std::to_string(line_no) + ": " + why); };
  std::string section;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trimmed(line);
    if (t.empty()) continue;
    std::istringstream words(t);
    if (t == "Atoms" || t.rfind("Atoms ", 0) == 0 || t == "Velocities") {
      section = t == "Velocities" ? "Velocities" : "Atoms";
      if (section == "Atoms" && atoms < 0) return fail("Atoms section before the 'N atoms' header line");
      continue;
    }
    if (section.empty()) {
      double a = 0, b = 0;
      std::string w1, w2;
      if (t.find(" atoms") != std::string::npos && (words >> atoms)) continue;
      std::istringstream box(t);
      if (box >> a >> b >> w1 >> w2) {
        if (w1 == "xlo") { data.box_lo_m.x = a; data.box_hi_m.x = b; }
        if (w1 == "ylo") { data.box_lo_m.y = a; data.box_hi_m.y = b; }
        if (w1 == "zlo") { data.box_lo_m.z = a; data.box_hi_m.z = b; }
      }
      continue;  // other header lines (atom types, ...) carry nothing we need
    }
    if (section == "Atoms") {
      long id = 0;
      int type = 0;
      double diameter = 0, density = 0;
      ParticleSpec p;
      if (!(words >> id >> type >> diameter >> density >> p.position_m.x >> p.position_m.y >> p.position_m.z)) {
        return fail("expected 'id type diameter density x y z' (atom_style granular)");
      }
      if (!(diameter > 0.0) || !(density > 0.0) || type < 1) return fail("diameter and density must be > 0, type >= 1");
      if (!std::isfinite(p.position_m.x) || !std::isfinite(p.position_m.y) || !std::isfinite(p.position_m.z)) {
        return fail("position is not finite");
      }
      if (!index_of_id.emplace(id, data.particles.size()).second) return fail("atom id " + std::to_string(id) + " repeated");
      p.radius_m = 0.5 * diameter;
      p.material = static_cast<unsigned>(type - 1);
      data.particles.push_back(p);
      data.atom_type.push_back(type);
      data.density_kg_m3.push_back(density);
      ids.push_back(id);
    } else {
      long id = 0;
      Vec3 v, w;
      if (!(words >> id >> v.x >> v.y >> v.z >> w.x >> w.y >> w.z)) {
        return fail("expected 'id vx vy vz wx wy wz' (granular velocities)");
      }
      auto it = index_of_id.find(id);
      if (it == index_of_id.end()) return fail("velocity for unknown atom id " + std::to_string(id));
      data.particles[it->second].velocity_m_s = v;
      data.particles[it->second].omega_rad_s = w;
    }
  }
  if (atoms < 0) return R::failure(path + ": no 'N atoms' header line");
  if (static_cast<long>(data.particles.size()) != atoms) {
    return R::failure(path + ": header says " + std::to_string(atoms) + " atoms, Atoms section has " +
                      std::to_string(data.particles.size()));
  }
  // Order by atom id, so that the particle order is that of the file's ids.
  std::vector<std::size_t> order(ids.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
  LammpsGranularData sorted;
  sorted.box_lo_m = data.box_lo_m;
  sorted.box_hi_m = data.box_hi_m;
  for (auto i : order) {
    sorted.particles.push_back(data.particles[i]);
    sorted.atom_type.push_back(data.atom_type[i]);
    sorted.density_kg_m3.push_back(data.density_kg_m3[i]);
    sorted.atom_id.push_back(ids[i]);
  }
  return sorted;
}

}  // namespace plowshare::dem
