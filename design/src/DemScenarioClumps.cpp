// Scenario sections for rigid clumps: [[clump_template]], [[clump]] and [[insert]] entries
// that name a clump_template instead of a sphere template.
#include <cmath>

#include "DemScenarioSections.h"
#include "dem/ClumpTemplate.h"
#include "dem/HcpLatticeSampler.h"

namespace plowshare::design::scenario {

using dem::Vec3;

namespace {

const ClumpTemplateRef& clump_template_ref(const Context& c, const DemScenarioTable& t) {
  const std::string name = t.string("clump_template");
  auto it = c.clump_templates.find(name);
  if (it == c.clump_templates.end()) t.fail("clump_template", "unknown clump template '" + name + "'");
  return it->second;
}

}  // namespace

void parse_clump_template(Context& c, const DemScenarioTable& t, DemScenario& s) {
  t.allow_only({"name", "material", "shape", "largest_extent_m", "spheres", "cells_across"});
  const std::string name = t.string("name");
  if (c.clump_templates.count(name)) t.fail("name", "duplicate clump template '" + name + "'");
  ClumpTemplateRef ref;
  ref.material = material_ref(c, t, "material");
  const auto cells = t.integer_or("cells_across", 160);
  if (cells < 20 || cells > 2000) t.fail("cells_across", "must be between 20 and 2000");
  const std::string shape = t.string_or("shape", "spheres");
  dem::Result<dem::ClumpTemplate> made = dem::Result<dem::ClumpTemplate>::failure("");
  if (shape == "corn_starch") {
    if (t.has("spheres")) t.fail("spheres", "shape \"corn_starch\" takes largest_extent_m, not spheres");
    made = dem::corn_starch_clump(t.positive("largest_extent_m"), int(cells));
  } else if (shape == "spheres") {
    if (t.has("largest_extent_m")) t.fail("largest_extent_m", "only for shape = \"corn_starch\"");
    const toml::node* n = t.node("spheres");
    const toml::array* a = n ? n->as_array() : nullptr;
    if (!a || a->empty()) t.fail("spheres", "must be a non-empty array of { centre_m = [x, y, z], radius_m = r }");
    std::vector<dem::ClumpSphere> members;
    for (std::size_t k = 0; k < a->size(); ++k) {
      const toml::table* m = a->get(k)->as_table();
      if (!m) t.fail("spheres", "must be a non-empty array of { centre_m = [x, y, z], radius_m = r }");
      const DemScenarioTable mt(*m, t.file(), t.key_path("spheres") + "[" + std::to_string(k) + "]");
      mt.allow_only({"centre_m", "radius_m"});
      members.push_back({mt.vec3("centre_m"), mt.in_range("radius_m", 1e-7, 100.0, "m")});
    }
    made = dem::make_clump_template(name, std::move(members), int(cells));
  } else {
    t.fail("shape", "must be \"spheres\" or \"corn_starch\"");
  }
  if (!made) t.fail_here(made.error());
  dem::ClumpTemplate tmpl = std::move(made).value();
  tmpl.name = name;
  ref.index = unsigned(s.simulation.clump_templates.size());
  s.simulation.clump_templates.push_back(std::move(tmpl));
  c.clump_templates[name] = ref;
}

void parse_clump(const Context& c, const DemScenarioTable& t, DemScenario& s) {
  t.allow_only({"clump_template", "position_m", "orientation_wxyz", "velocity_m_s",
                "angular_velocity_rad_s", "family"});
  const ClumpTemplateRef& ref = clump_template_ref(c, t);
  dem::ClumpSpec k;
  k.template_index = ref.index;
  k.material = ref.material;
  k.position_m = t.vec3("position_m");
  if (const toml::node* n = t.node("orientation_wxyz")) {
    const toml::array* a = n->as_array();
    if (!a || a->size() != 4)
      t.fail("orientation_wxyz", "must be a quaternion [w, x, y, z]");
    double q[4];
    for (std::size_t i = 0; i < 4; ++i) {
      const auto v = a->get(i)->value<double>();
      if (!v || !std::isfinite(*v)) t.fail("orientation_wxyz", "must be a quaternion [w, x, y, z] of numbers");
      q[i] = *v;
    }
    k.orientation = {q[0], q[1], q[2], q[3]};
    if (!(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] > 0.0))
      t.fail("orientation_wxyz", "must not be zero");
    k.orientation = k.orientation.normalized();
  }
  k.velocity_m_s = t.vec3_or("velocity_m_s", {});
  k.omega_rad_s = t.vec3_or("angular_velocity_rad_s", {});
  k.family = t.family_or("family", 0);
  s.simulation.clumps.push_back(k);
}

void parse_clump_insert(const Context& c, const DemScenarioTable& t, DemScenario& s, std::size_t index) {
  const std::string kind = t.string("kind");
  const ClumpTemplateRef& ref = clump_template_ref(c, t);
  const dem::ClumpTemplate& tmpl = s.simulation.clump_templates[ref.index];
  dem::ClumpSpec proto;
  proto.template_index = ref.index;
  proto.material = ref.material;
  proto.velocity_m_s = t.vec3_or("velocity_m_s", {});
  proto.family = t.family_or("family", 0);
  const auto seed = std::uint64_t(t.integer_or("seed", std::int64_t(index) + 1));
  if (kind == "hcp") {
    t.allow_only({"kind", "clump_template", "region", "spacing_m", "velocity_m_s", "family", "seed"});
    DemClumpLatticeFill f;
    f.region = parse_region(t, "region");
    f.spacing_m = t.has("spacing_m") ? t.positive("spacing_m") : 0.0;
    if (t.has("spacing_m") && f.spacing_m < 2.0 * tmpl.bounding_radius_m)
      t.fail("spacing_m", "must be at least the clump's bounding diameter " +
                              std::to_string(2.0 * tmpl.bounding_radius_m) + " m");
    const double spacing = f.spacing_m > 0.0 ? f.spacing_m : 2.0 * tmpl.bounding_radius_m;
    refuse_past_max_particles(t, "region", dem::hcp_sites_in(f.region.volume_m3(), spacing) * double(tmpl.members.size()),
                              s, "an hcp lattice of clumps over this region");
    f.prototype = proto;
    f.seed = seed;
    s.clump_lattice_fills.push_back(f);
  } else if (kind == "random") {
    t.allow_only({"kind", "clump_template", "region", "count", "mass_kg", "seed", "min_gap_m",
                  "velocity_m_s", "family"});
    DemClumpRandomFill f;
    f.fill.region = parse_region(t, "region");
    const auto count = t.integer_or("count", 0);
    if (count < 0) t.fail("count", "must be >= 0");
    f.fill.target_count = std::size_t(count);
    f.fill.target_mass_kg = t.non_negative_or("mass_kg", 0.0);
    if ((f.fill.target_count > 0) == (f.fill.target_mass_kg > 0.0))
      t.fail_here("set exactly one of count and mass_kg");
    f.fill.min_gap_m = t.non_negative_or("min_gap_m", 0.0);
    f.fill.seed = seed;
    f.fill.density_kg_m3 = s.simulation.materials[ref.material].density_kg_m3;
    const double clumps = f.fill.target_count > 0 ? double(f.fill.target_count)
                                                  : f.fill.target_mass_kg / (tmpl.volume_m3 * f.fill.density_kg_m3);
    refuse_past_max_particles(t, f.fill.target_count > 0 ? "count" : "mass_kg", clumps * double(tmpl.members.size()), s,
                              "this random fill of clumps");
    f.fill.velocity_m_s = proto.velocity_m_s;
    f.prototype = proto;
    f.location = t.location();
    s.clump_random_fills.push_back(f);
  } else if (kind == "inflow") {
    t.allow_only({"kind", "clump_template", "region", "mass_rate_kg_s", "start_time_s", "end_time_s",
                  "seed", "velocity_m_s", "family"});
    dem::InflowSettings f;
    f.region = parse_region(t, "region");
    f.mass_rate_kg_s = t.positive("mass_rate_kg_s");
    f.clump_template = int(ref.index);
    f.material = ref.material;
    f.velocity_m_s = proto.velocity_m_s;
    f.family = t.has("family") ? proto.family : unsigned(1000 + index);
    f.start_time_s = t.non_negative_or("start_time_s", 0.0);
    f.end_time_s = t.number_or("end_time_s", 1e300);
    if (f.end_time_s <= f.start_time_s) t.fail("end_time_s", "must be after start_time_s");
    f.seed = seed;
    s.inflows.push_back(f);
  } else {
    t.fail("kind", "must be \"hcp\", \"random\" or \"inflow\" for clumps");
  }
}

}  // namespace plowshare::design::scenario
