#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <numbers>

#include "DemScenarioTable.h"
#include "dem/ContactModelRegistry.h"
#include "design/DemScenario.h"

namespace plowshare::design {
namespace {

using dem::Vec3;

struct Template {
  unsigned material = 0;
  double min_radius_m = 0.0;
  double max_radius_m = 0.0;
};

struct Context {
  std::string file;
  std::map<std::string, unsigned> materials;
  std::map<std::string, Template> templates;
};

void for_each_table(const DemScenarioTable& root, const toml::table& doc, std::string_view key,
                    const std::function<void(const DemScenarioTable&, std::size_t)>& fn) {
  const toml::node* n = doc.get(key);
  if (!n) return;
  const toml::array* a = n->as_array();
  if (!a) root.fail(key, "must be an array of tables ([[" + std::string(key) + "]])");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table* t = a->get(i)->as_table();
    if (!t) root.fail(key, "must be an array of tables ([[" + std::string(key) + "]])");
    fn(DemScenarioTable(*t, root.file(), std::string(key) + "[" + std::to_string(i) + "]"), i);
  }
}

unsigned material_ref(const Context& c, const DemScenarioTable& t, std::string_view key) {
  const std::string name = t.string(key);
  auto it = c.materials.find(name);
  if (it == c.materials.end()) t.fail(key, "unknown material '" + name + "'");
  return it->second;
}

void coefficients(const DemScenarioTable& t, double& e, double& mu, double& crr) {
  e = t.number_or("restitution", e);
  if (!(e > 0.0 && e <= 1.0)) t.fail("restitution", "must be in (0, 1]");
  mu = t.non_negative_or("friction", mu);
  crr = t.non_negative_or("rolling_resistance", crr);
}

dem::Region parse_region(const DemScenarioTable& parent, std::string_view key) {
  auto t = parent.table(key);
  if (!t) parent.fail(key, "missing required table");
  dem::Region r;
  const std::string shape = t->string("shape");
  if (shape == "box") {
    t->allow_only({"shape", "min_m", "max_m"});
    r.shape = dem::Region::Shape::box;
    r.min_m = t->vec3("min_m");
    r.max_m = t->vec3("max_m");
    if (!(r.max_m.x > r.min_m.x && r.max_m.y > r.min_m.y && r.max_m.z > r.min_m.z))
      t->fail("max_m", "must exceed min_m on every axis");
  } else if (shape == "cylinder") {
    t->allow_only({"shape", "axis_start_m", "axis_direction", "radius_m", "length_m"});
    r.shape = dem::Region::Shape::cylinder;
    r.axis_start_m = t->vec3("axis_start_m");
    r.axis_direction = t->vec3("axis_direction");
    if (!(norm(r.axis_direction) > 0.0)) t->fail("axis_direction", "must be non-zero");
    r.radius_m = t->positive("radius_m");
    r.length_m = t->positive("length_m");
  } else {
    t->fail("shape", "must be \"box\" or \"cylinder\"");
  }
  return r;
}

void parse_simulation(const DemScenarioTable& t, DemScenario& s) {
  t.allow_only({"duration_s", "time_step_s", "max_impact_speed_m_s", "gravity_m_s2", "skin_m",
                "threads"});
  s.schedule.end_time_s = t.positive("duration_s");
  if (t.has("time_step_s")) s.simulation.time_step_s = t.positive("time_step_s");
  if (t.has("max_impact_speed_m_s"))
    s.simulation.max_impact_speed_m_s = t.positive("max_impact_speed_m_s");
  s.simulation.gravity_m_s2 = t.vec3_or("gravity_m_s2", {0, 0, -9.81});
  if (t.has("skin_m")) s.simulation.skin_m = t.positive("skin_m");
  const auto threads = t.integer_or("threads", 0);
  if (threads < 0 || threads > 1024) t.fail("threads", "must be between 0 (automatic) and 1024");
  s.simulation.threads = int(threads);
}

void parse_models(const DemScenarioTable& t, DemScenario& s) {
  t.allow_only({"normal", "damping", "tangential", "rolling", "cohesion",
                "rolling_wait_collision_time", "epsd_stiffness_factor"});
  auto& m = s.simulation.models;
  const std::pair<const char*, dem::ContactSlot> slots[] = {
      {"normal", dem::ContactSlot::normal},         {"damping", dem::ContactSlot::damping},
      {"tangential", dem::ContactSlot::tangential}, {"rolling", dem::ContactSlot::rolling},
      {"cohesion", dem::ContactSlot::cohesion}};
  for (const auto& [key, slot] : slots)
    if (t.has(key))
      if (auto e = dem::select_contact_model(slot, t.string(key), m)) t.fail(key, *e);
  m.constant_torque.wait_collision_time =
      t.boolean_or("rolling_wait_collision_time", m.constant_torque.wait_collision_time);
  if (t.has("epsd_stiffness_factor")) m.epsd.stiffness_factor = t.positive("epsd_stiffness_factor");
  if (auto e = m.validate()) t.fail_here(*e);
}

void parse_wall(const Context& c, const DemScenarioTable& t, DemScenario& s) {
  dem::WallSettings w;
  w.name = t.string("name");
  w.material = material_ref(c, t, "material");
  const std::string kind = t.string("kind");
  if (kind == "plane") {
    t.allow_only({"name", "material", "kind", "point_m", "normal", "rotation"});
    w.shape = dem::WallShape::plane;
    w.point_m = t.vec3("point_m");
    w.normal = t.vec3("normal");
    if (!(norm(w.normal) > 0.0)) t.fail("normal", "must be non-zero");
    w.normal = w.normal * (1.0 / norm(w.normal));
  } else if (kind == "box") {
    t.allow_only({"name", "material", "kind", "min_m", "max_m", "open_faces", "rotation"});
    w.shape = dem::WallShape::box;
    w.min_m = t.vec3("min_m");
    w.max_m = t.vec3("max_m");
    if (!(w.max_m.x > w.min_m.x && w.max_m.y > w.min_m.y && w.max_m.z > w.min_m.z))
      t.fail("max_m", "must exceed min_m on every axis");
    if (const toml::node* n = t.node("open_faces")) {
      const toml::array* a = n->as_array();
      if (!a) t.fail("open_faces", "must be an array of face names");
      const char* names[6] = {"x-", "x+", "y-", "y+", "z-", "z+"};
      for (const auto& e : *a) {
        const auto v = e.value<std::string>();
        int k = -1;
        for (int i = 0; i < 6; ++i)
          if (v && *v == names[i]) k = i;
        if (k < 0) t.fail("open_faces", "face names are x-, x+, y-, y+, z-, z+");
        w.open_faces[k] = true;
      }
    }
  } else if (kind == "cylinder") {
    t.allow_only({"name", "material", "kind", "axis_start_m", "axis_direction", "radius_m",
                  "length_m", "cap_start", "cap_end", "rotation"});
    w.shape = dem::WallShape::cylinder;
    w.axis_start_m = t.vec3("axis_start_m");
    w.axis_direction = t.vec3("axis_direction");
    if (!(norm(w.axis_direction) > 0.0)) t.fail("axis_direction", "must be non-zero");
    w.radius_m = t.positive("radius_m");
    w.length_m = t.positive("length_m");
    w.cap_start = t.boolean_or("cap_start", true);
    w.cap_end = t.boolean_or("cap_end", true);
  } else {
    t.fail("kind", "must be \"plane\", \"box\" or \"cylinder\"");
  }
  if (auto r = t.table("rotation")) {
    r->allow_only({"origin_m", "axis", "omega_rad_s", "ramp_time_s", "start_time_s"});
    dem::RotationProfile p;
    p.origin_m = r->vec3("origin_m");
    p.axis = r->vec3("axis");
    if (!(norm(p.axis) > 0.0)) r->fail("axis", "must be non-zero");
    p.final_omega_rad_s = r->number("omega_rad_s");
    p.ramp_time_s = r->non_negative_or("ramp_time_s", 0.0);
    p.start_time_s = r->non_negative_or("start_time_s", 0.0);
    w.rotation = p;
  }
  for (const auto& other : s.simulation.walls)
    if (other.name == w.name) t.fail("name", "duplicate wall name '" + w.name + "'");
  s.simulation.walls.push_back(w);
}

void parse_insert(const Context& c, const DemScenarioTable& t, DemScenario& s, std::size_t index) {
  const std::string kind = t.string("kind");
  const std::string tname = t.string("template");
  auto it = c.templates.find(tname);
  if (it == c.templates.end()) t.fail("template", "unknown template '" + tname + "'");
  const Template& tp = it->second;
  const Vec3 velocity = t.vec3_or("velocity_m_s", {});
  const unsigned family = unsigned(t.integer_or("family", 0));
  if (kind == "hcp") {
    t.allow_only({"kind", "template", "region", "spacing_m", "velocity_m_s", "family"});
    if (tp.min_radius_m != tp.max_radius_m)
      t.fail("template", "a lattice fill needs a template with a single radius");
    DemLatticeFill f;
    f.region = parse_region(t, "region");
    f.spacing_m = t.has("spacing_m") ? t.positive("spacing_m") : 2.0 * tp.max_radius_m;
    if (f.spacing_m < 2.0 * tp.max_radius_m) t.fail("spacing_m", "must be at least the diameter");
    f.particle.radius_m = tp.max_radius_m;
    f.particle.material = tp.material;
    f.particle.velocity_m_s = velocity;
    f.particle.family = family;
    s.lattice_fills.push_back(f);
  } else if (kind == "random") {
    t.allow_only({"kind", "template", "region", "count", "mass_kg", "seed", "min_gap_m",
                  "velocity_m_s", "family"});
    dem::RandomFillSettings f;
    f.region = parse_region(t, "region");
    f.min_radius_m = tp.min_radius_m;
    f.max_radius_m = tp.max_radius_m;
    f.material = tp.material;
    f.family = family;
    f.velocity_m_s = velocity;
    const auto count = t.integer_or("count", 0);
    if (count < 0) t.fail("count", "must be >= 0");
    f.target_count = std::size_t(count);
    f.target_mass_kg = t.non_negative_or("mass_kg", 0.0);
    if ((f.target_count > 0) == (f.target_mass_kg > 0.0))
      t.fail_here("set exactly one of count and mass_kg");
    f.min_gap_m = t.non_negative_or("min_gap_m", 0.0);
    f.seed = std::uint64_t(t.integer_or("seed", std::int64_t(index) + 1));
    f.density_kg_m3 = s.simulation.materials[tp.material].density_kg_m3;
    s.random_fills.push_back(f);
    s.random_fill_locations.push_back(t.location());
  } else if (kind == "inflow") {
    t.allow_only({"kind", "template", "region", "mass_rate_kg_s", "start_time_s", "end_time_s",
                  "seed", "velocity_m_s", "family"});
    dem::InflowSettings f;
    f.region = parse_region(t, "region");
    f.mass_rate_kg_s = t.positive("mass_rate_kg_s");
    f.min_radius_m = tp.min_radius_m;
    f.max_radius_m = tp.max_radius_m;
    f.material = tp.material;
    f.velocity_m_s = velocity;
    // Each inflow counts its own family: default to a unique one.
    f.family = t.has("family") ? family : unsigned(1000 + index);
    f.start_time_s = t.non_negative_or("start_time_s", 0.0);
    f.end_time_s = t.number_or("end_time_s", 1e300);
    if (f.end_time_s <= f.start_time_s) t.fail("end_time_s", "must be after start_time_s");
    f.seed = std::uint64_t(t.integer_or("seed", std::int64_t(index) + 1));
    s.inflows.push_back(f);
  } else {
    t.fail("kind", "must be \"hcp\", \"random\" or \"inflow\"");
  }
}

void check_explicit_overlaps(const std::vector<dem::ParticleSpec>& p,
                             const std::vector<DemScenarioTable>& where) {
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return p[a].position_m.x < p[b].position_m.x;
  });
  double r_max = 0.0;
  for (const auto& q : p) r_max = std::max(r_max, q.radius_m);
  for (std::size_t a = 0; a < order.size(); ++a)
    for (std::size_t b = a + 1; b < order.size(); ++b) {
      const auto& i = p[order[a]];
      const auto& j = p[order[b]];
      if (j.position_m.x - i.position_m.x > 2.0 * r_max) break;
      if (norm(i.position_m - j.position_m) < i.radius_m + j.radius_m) {
        const std::size_t later = std::max(order[a], order[b]);
        const std::size_t earlier = std::min(order[a], order[b]);
        where[later].fail("position_m", "overlaps particle[" + std::to_string(earlier) + "]");
      }
    }
}

DemScenario parse(const toml::table& doc, const std::string& file, const std::string& override_out) {
  DemScenario s;
  Context c;
  c.file = file;
  const DemScenarioTable root(doc, file, "");
  root.allow_only({"simulation", "models", "material", "particle_pair", "wall_pair", "template",
                   "particle", "insert", "wall", "output"});
  auto sim = root.table("simulation");
  if (!sim) root.fail("simulation", "missing required table [simulation]");
  parse_simulation(*sim, s);
  if (auto m = root.table("models")) parse_models(*m, s);

  for_each_table(root, doc, "material", [&](const DemScenarioTable& t, std::size_t) {
    t.allow_only({"name", "youngs_modulus_pa", "poisson_ratio", "density_kg_m3", "restitution",
                  "friction", "rolling_resistance"});
    dem::Material m;
    m.name = t.string("name");
    if (c.materials.count(m.name)) t.fail("name", "duplicate material '" + m.name + "'");
    m.youngs_modulus_pa = t.positive("youngs_modulus_pa");
    m.poisson_ratio = t.number_or("poisson_ratio", 0.3);
    if (!(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5))
      t.fail("poisson_ratio", "must be in (-1, 0.5)");
    m.density_kg_m3 = t.positive("density_kg_m3");
    coefficients(t, m.restitution, m.friction, m.rolling_resistance);
    c.materials[m.name] = unsigned(s.simulation.materials.size());
    s.simulation.materials.push_back(m);
  });
  if (s.simulation.materials.empty()) root.fail("material", "define at least one [[material]]");

  for_each_table(root, doc, "particle_pair", [&](const DemScenarioTable& t, std::size_t) {
    t.allow_only({"materials", "restitution", "friction", "rolling_resistance"});
    const toml::node* n = t.node("materials");
    const toml::array* a = n ? n->as_array() : nullptr;
    if (!a || a->size() != 2 || !a->get(0)->is_string() || !a->get(1)->is_string())
      t.fail("materials", "must be an array of two material names");
    dem::PairProperties p;
    for (int k = 0; k < 2; ++k) {
      const std::string name = a->get(k)->value<std::string>().value();
      auto it = c.materials.find(name);
      if (it == c.materials.end()) t.fail("materials", "unknown material '" + name + "'");
      (k == 0 ? p.material_a : p.material_b) = it->second;
    }
    const auto& ma = s.simulation.materials[p.material_a];
    const auto& mb = s.simulation.materials[p.material_b];
    p.restitution = 0.5 * (ma.restitution + mb.restitution);
    p.friction = 0.5 * (ma.friction + mb.friction);
    p.rolling_resistance = 0.5 * (ma.rolling_resistance + mb.rolling_resistance);
    coefficients(t, p.restitution, p.friction, p.rolling_resistance);
    s.simulation.particle_pairs.push_back(p);
  });
  for_each_table(root, doc, "wall_pair", [&](const DemScenarioTable& t, std::size_t) {
    t.allow_only({"particle_material", "wall_material", "restitution", "friction",
                  "rolling_resistance"});
    dem::PairProperties p;
    p.material_a = material_ref(c, t, "particle_material");
    p.material_b = material_ref(c, t, "wall_material");
    const auto& ma = s.simulation.materials[p.material_a];
    const auto& mb = s.simulation.materials[p.material_b];
    p.restitution = 0.5 * (ma.restitution + mb.restitution);
    p.friction = 0.5 * (ma.friction + mb.friction);
    p.rolling_resistance = 0.5 * (ma.rolling_resistance + mb.rolling_resistance);
    coefficients(t, p.restitution, p.friction, p.rolling_resistance);
    s.simulation.wall_pairs.push_back(p);
  });

  for_each_table(root, doc, "template", [&](const DemScenarioTable& t, std::size_t) {
    t.allow_only({"name", "material", "radius_m", "min_radius_m", "max_radius_m"});
    const std::string name = t.string("name");
    if (c.templates.count(name)) t.fail("name", "duplicate template '" + name + "'");
    Template tp;
    tp.material = material_ref(c, t, "material");
    if (t.has("radius_m")) {
      if (t.has("min_radius_m") || t.has("max_radius_m"))
        t.fail("radius_m", "give either radius_m or min_radius_m/max_radius_m");
      tp.min_radius_m = tp.max_radius_m = t.positive("radius_m");
    } else {
      tp.min_radius_m = t.positive("min_radius_m");
      tp.max_radius_m = t.positive("max_radius_m");
      if (tp.max_radius_m < tp.min_radius_m) t.fail("max_radius_m", "must be >= min_radius_m");
    }
    c.templates[name] = tp;
  });

  std::vector<DemScenarioTable> particle_tables;
  for_each_table(root, doc, "particle", [&](const DemScenarioTable& t, std::size_t) {
    t.allow_only({"template", "position_m", "velocity_m_s", "angular_velocity_rad_s", "family"});
    const std::string tname = t.string("template");
    auto it = c.templates.find(tname);
    if (it == c.templates.end()) t.fail("template", "unknown template '" + tname + "'");
    if (it->second.min_radius_m != it->second.max_radius_m)
      t.fail("template", "an explicit particle needs a template with a single radius");
    dem::ParticleSpec p;
    p.radius_m = it->second.max_radius_m;
    p.material = it->second.material;
    p.position_m = t.vec3("position_m");
    p.velocity_m_s = t.vec3_or("velocity_m_s", {});
    p.omega_rad_s = t.vec3_or("angular_velocity_rad_s", {});
    p.family = unsigned(t.integer_or("family", 0));
    s.simulation.particles.push_back(p);
    particle_tables.push_back(t);
  });
  check_explicit_overlaps(s.simulation.particles, particle_tables);

  for_each_table(root, doc, "wall",
                 [&](const DemScenarioTable& t, std::size_t) { parse_wall(c, t, s); });
  for_each_table(root, doc, "insert", [&](const DemScenarioTable& t, std::size_t i) {
    parse_insert(c, t, s, i);
  });
  if (s.simulation.particles.empty() && s.lattice_fills.empty() && s.random_fills.empty() &&
      s.inflows.empty())
    root.fail("particle", "the scenario has no particles: add [[particle]] or [[insert]]");

  // Radii that may appear later, for the time step and the neighbour cut-off.
  for (const auto& [name, tp] : c.templates) {
    auto& sm = s.simulation;
    sm.expected_min_radius_m =
        sm.expected_min_radius_m > 0 ? std::min(sm.expected_min_radius_m, tp.min_radius_m)
                                     : tp.min_radius_m;
    sm.expected_max_radius_m = std::max(sm.expected_max_radius_m, tp.max_radius_m);
  }

  auto out = root.table("output");
  if (out) {
    out->allow_only({"file", "sample_every_s", "snapshot_every_s", "checkpoint_every_s",
                     "checkpoint_file", "restart_from", "flush_every_samples"});
    s.schedule.sample_every_s = out->non_negative_or("sample_every_s", 0.0);
    s.schedule.snapshot_every_s = out->non_negative_or("snapshot_every_s", 0.0);
    s.schedule.checkpoint_every_s = out->non_negative_or("checkpoint_every_s", 0.0);
    const auto flush = out->integer_or("flush_every_samples", 50);
    if (flush < 1) out->fail("flush_every_samples", "must be >= 1");
    s.flush_every_samples = unsigned(flush);
    s.restart_from = out->string_or("restart_from", "");
  }
  const std::string stem = std::filesystem::path(file).stem().string();
  if (!override_out.empty()) {
    s.output_path = override_out.size() > 3 && override_out.ends_with(".h5")
                        ? override_out
                        : (std::filesystem::path(override_out) / (stem + ".h5")).string();
  } else if (out && out->has("file")) {
    s.output_path = out->string("file");
  } else {
    root.fail("output", "missing [output] file (or give an output folder on the command line)");
  }
  std::string checkpoint = out ? out->string_or("checkpoint_file", "") : "";
  if (checkpoint.empty())
    checkpoint = std::filesystem::path(s.output_path).replace_extension(".checkpoint").string();
  s.schedule.checkpoint_path = checkpoint;
  return s;
}

}  // namespace

dem::Result<DemScenario> parse_dem_scenario(const std::string& text,
                                            const std::string& source_name,
                                            const std::string& output_override) {
  try {
    toml::table doc = toml::parse(text, source_name);
    return parse(doc, source_name, output_override);
  } catch (const toml::parse_error& e) {
    return dem::Result<DemScenario>::failure(source_name + ":" +
                                             std::to_string(e.source().begin.line) +
                                             ": TOML syntax: " + std::string(e.description()));
  } catch (const DemScenarioError& e) {
    return dem::Result<DemScenario>::failure(e.what());
  }
}

}  // namespace plowshare::design
