#include "design/mixer/RunFileGrains.h"

#include <algorithm>
#include <cstdio>
#include <numbers>

#include "dem/Hdf5Tables.h"

namespace plowshare::design::mixer {
namespace {

using R = dem::Result<std::vector<GrainSnapshot>>;

// A dataset of a snapshot with the rows and columns it must have.
dem::Result<std::vector<double>> column(const std::string& path, const std::string& name, std::size_t rows,
                                        std::size_t columns) {
  auto d = dem::read_hdf5_dataset(path, name);
  if (!d) return dem::Result<std::vector<double>>::failure(d.error());
  std::vector<double> v = d->real.empty() ? std::vector<double>(d->index.begin(), d->index.end()) : std::move(d->real);
  if (v.size() != rows * columns)
    return dem::Result<std::vector<double>>::failure(path + ": " + name + " has " + std::to_string(v.size()) +
                                                     " values, expected " + std::to_string(rows * columns));
  return v;
}

}  // namespace

R read_grain_snapshots(const std::string& path, const std::vector<unsigned>& reference) {
  auto is_reference = [&](double material) {
    return std::find(reference.begin(), reference.end(), unsigned(material)) != reference.end();
  };
  std::vector<double> template_volume;
  for (std::size_t k = 0;; ++k) {
    const auto v = dem::read_hdf5_number_attribute(path, "/clump_templates/" + std::to_string(k), "volume_m3");
    if (!v) break;
    template_volume.push_back(*v);
  }
  // One state group (a snapshot or /final) as grains; the error names the dataset.
  auto read_state = [&](const std::string& g, GrainSnapshot& s) -> dem::ErrorText {
    s.time_s = dem::read_hdf5_number_attribute(path, g, "time_s").value_or(0.0);
    auto radius = dem::read_hdf5_dataset(path, g + "/radius");
    if (!radius) return radius.error();
    const std::size_t n = radius->real.size();
    auto position = column(path, g + "/position", n, 3);
    auto material = column(path, g + "/material", n, 1);
    auto body = column(path, g + "/body", n, 1);
    if (!position) return position.error();
    if (!material) return material.error();
    if (!body) return body.error();
    for (std::size_t i = 0; i < n; ++i) {
      if (body.value()[i] >= 0.0) continue;  // a clump's member (free spheres carry -1): the clump counts below
      const double r = radius->real[i];
      s.grains.push_back({{position.value()[3 * i], position.value()[3 * i + 1], position.value()[3 * i + 2]},
                          4.0 / 3.0 * std::numbers::pi * r * r * r, is_reference(material.value()[i])});
    }
    if (!dem::hdf5_has_dataset(path, g + "/clumps/position")) return std::nullopt;
    auto which = dem::read_hdf5_dataset(path, g + "/clumps/template");
    if (!which) return which.error();
    const std::vector<double> t_of = which->real.empty() ? std::vector<double>(which->index.begin(), which->index.end())
                                                         : which->real;
    const std::size_t b = t_of.size();
    auto centre = column(path, g + "/clumps/position", b, 3);
    auto clump_material = column(path, g + "/clumps/material", b, 1);
    if (!centre) return centre.error();
    if (!clump_material) return clump_material.error();
    for (std::size_t c = 0; c < b; ++c) {
      const std::size_t t = std::size_t(t_of[c]);
      if (t >= template_volume.size())
        return path + ": " + g + "/clumps/template names template " + std::to_string(t) + " without /clump_templates/" +
               std::to_string(t) + " volume_m3";
      s.grains.push_back({{centre.value()[3 * c], centre.value()[3 * c + 1], centre.value()[3 * c + 2]},
                          template_volume[t], is_reference(clump_material.value()[c])});
    }
    return std::nullopt;
  };
  std::vector<GrainSnapshot> out;
  for (std::size_t k = 0;; ++k) {
    char group[32];
    std::snprintf(group, sizeof group, "/snapshots/%06zu", k);
    if (!dem::hdf5_has_dataset(path, std::string(group) + "/radius")) break;
    GrainSnapshot s;
    if (auto e = read_state(group, s)) return R::failure(*e);
    out.push_back(std::move(s));
  }
  // The final state is written apart from the snapshots, however the cadence fell.
  if (dem::hdf5_has_dataset(path, "/final/radius")) {
    GrainSnapshot s;
    if (auto e = read_state("/final", s)) return R::failure(*e);
    if (out.empty() || s.time_s > out.back().time_s) out.push_back(std::move(s));
  }
  if (out.empty()) return R::failure(path + ": no snapshot to read (expected /snapshots/000000)");
  return out;
}

}  // namespace plowshare::design::mixer
