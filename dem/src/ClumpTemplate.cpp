#include "dem/ClumpTemplate.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace plowshare::dem {
namespace {

struct Moments {
  double v = 0.0;
  double x = 0.0, y = 0.0, z = 0.0;                    // first moments
  double xx = 0.0, yy = 0.0, zz = 0.0, xy = 0.0, xz = 0.0, yz = 0.0;  // second moments
};

// Integrates over the union: a grid in (x, y) and, along each column, the exact union of the
// spheres' z-intervals, so only the two in-plane directions carry a discretisation error.
Moments union_moments(const std::vector<ClumpSphere>& s, int cells_across) {
  Vec3 lo = s[0].centre_m, hi = s[0].centre_m;
  for (const auto& m : s) {
    const Vec3 r{m.radius_m, m.radius_m, m.radius_m};
    const Vec3 a = m.centre_m - r, b = m.centre_m + r;
    lo = {std::min(lo.x, a.x), std::min(lo.y, a.y), std::min(lo.z, a.z)};
    hi = {std::max(hi.x, b.x), std::max(hi.y, b.y), std::max(hi.z, b.z)};
  }
  const double h = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}) / cells_across;
  const int nx = int(std::ceil((hi.x - lo.x) / h)), ny = int(std::ceil((hi.y - lo.y) / h));
  Moments m;
  std::vector<std::pair<double, double>> intervals;
  for (int i = 0; i < nx; ++i) {
    const double x = lo.x + (i + 0.5) * h;
    for (int j = 0; j < ny; ++j) {
      const double y = lo.y + (j + 0.5) * h;
      intervals.clear();
      for (const auto& sp : s) {
        const double d2 = (x - sp.centre_m.x) * (x - sp.centre_m.x) + (y - sp.centre_m.y) * (y - sp.centre_m.y);
        const double r2 = sp.radius_m * sp.radius_m;
        if (d2 >= r2) continue;
        const double half = std::sqrt(r2 - d2);
        intervals.emplace_back(sp.centre_m.z - half, sp.centre_m.z + half);
      }
      if (intervals.empty()) continue;
      std::sort(intervals.begin(), intervals.end());
      double z0 = intervals[0].first, z1 = intervals[0].second;
      auto add = [&](double a, double b) {
        const double area = h * h;
        const double len = b - a, s1 = 0.5 * (b * b - a * a), s2 = (b * b * b - a * a * a) / 3.0;
        // Cell-averaged x^2 and y^2 include the cell's own spread, h^2 / 12.
        const double x2 = x * x + h * h / 12.0, y2 = y * y + h * h / 12.0;
        m.v += area * len;
        m.x += area * x * len;
        m.y += area * y * len;
        m.z += area * s1;
        m.xx += area * x2 * len;
        m.yy += area * y2 * len;
        m.zz += area * s2;
        m.xy += area * x * y * len;
        m.xz += area * x * s1;
        m.yz += area * y * s1;
      };
      for (std::size_t k = 1; k < intervals.size(); ++k) {
        if (intervals[k].first <= z1) {
          z1 = std::max(z1, intervals[k].second);
        } else {
          add(z0, z1);
          z0 = intervals[k].first;
          z1 = intervals[k].second;
        }
      }
      add(z0, z1);
    }
  }
  return m;
}

}  // namespace

Result<ClumpTemplate> make_clump_template(std::string name, std::vector<ClumpSphere> spheres,
                                          int cells_across) {
  if (spheres.empty()) return Result<ClumpTemplate>::failure("clump " + name + ": no spheres");
  for (const auto& s : spheres) {
    if (!(s.radius_m > 0.0) || !std::isfinite(s.radius_m)) {
      return Result<ClumpTemplate>::failure("clump " + name + ": every sphere radius must be > 0");
    }
  }
  if (cells_across < 20) return Result<ClumpTemplate>::failure("clump " + name + ": cells_across must be >= 20");
  if (spheres.size() == 1) {
    // Exactly a sphere (no grid error), so that a one-sphere clump moves as the same sphere.
    const double r = spheres[0].radius_m;
    ClumpTemplate t;
    t.name = std::move(name);
    t.volume_m3 = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const double moment = 0.4 * t.volume_m3 * r * r;
    t.principal_moments_m5 = {moment, moment, moment};
    t.input_centre_of_mass_m = spheres[0].centre_m;
    t.members = {{{0.0, 0.0, 0.0}, r}};
    t.bounding_radius_m = r;
    return t;
  }
  const Moments m = union_moments(spheres, cells_across);
  const Vec3 c{m.x / m.v, m.y / m.v, m.z / m.v};
  // Second moments about the centre of mass, then the inertia tensor (per unit density).
  const double sxx = m.xx - m.v * c.x * c.x, syy = m.yy - m.v * c.y * c.y, szz = m.zz - m.v * c.z * c.z;
  const double sxy = m.xy - m.v * c.x * c.y, sxz = m.xz - m.v * c.x * c.z, syz = m.yz - m.v * c.y * c.z;
  Eigen::Matrix3d inertia;
  inertia << syy + szz, -sxy, -sxz, -sxy, sxx + szz, -syz, -sxz, -syz, sxx + syy;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
  Eigen::Matrix3d axes = eig.eigenvectors();  // columns: principal axes in the input frame
  if (axes.determinant() < 0.0) axes.col(2) *= -1.0;
  const Eigen::Quaterniond to_principal(axes.transpose());

  ClumpTemplate t;
  t.name = std::move(name);
  t.volume_m3 = m.v;
  t.input_centre_of_mass_m = c;
  t.to_principal = Quaternion{to_principal.w(), to_principal.x(), to_principal.y(), to_principal.z()}.normalized();
  t.principal_moments_m5 = {eig.eigenvalues()(0), eig.eigenvalues()(1), eig.eigenvalues()(2)};
  for (const auto& s : spheres) {
    const ClumpSphere member{t.to_principal.rotate(s.centre_m - c), s.radius_m};
    t.bounding_radius_m = std::max(t.bounding_radius_m, norm(member.centre_m) + member.radius_m);
    t.members.push_back(member);
  }
  return t;
}

Result<ClumpTemplate> corn_starch_clump(double largest_extent_m, int cells_across) {
  if (!(largest_extent_m > 0.0)) return Result<ClumpTemplate>::failure("corn starch clump: extent must be > 0");
  // Ten points on the unit sphere: Fibonacci start, then projected gradient descent on the
  // Coulomb energy (the Thomson problem; its minimum for ten points is known to be unique up
  // to rotation, a gyroelongated square bipyramid).
  const int n = 10;
  std::vector<Vec3> p(n);
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double r = std::sqrt(1.0 - z * z);
    const double phi = i * std::numbers::pi * (3.0 - std::sqrt(5.0));
    p[i] = {r * std::cos(phi), r * std::sin(phi), z};
  }
  for (int iter = 0; iter < 4000; ++iter) {
    std::vector<Vec3> force(n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (i == j) continue;
        const Vec3 d = p[i] - p[j];
        const double l = norm(d);
        force[i] += d * (1.0 / (l * l * l));
      }
    for (int i = 0; i < n; ++i) {
      const Vec3 tangential = force[i] - p[i] * dot(force[i], p[i]);
      const Vec3 q = p[i] + tangential * 0.01;
      p[i] = q * (1.0 / norm(q));
    }
  }
  const double central = 1.0, small = 3.0 / 8.0 * central, orbit = 13.0 / 10.0 * central;
  std::vector<ClumpSphere> s = {{{0, 0, 0}, central}};
  for (const auto& q : p) s.push_back({q * orbit, small});
  double extent = 0.0;
  for (const auto& a : s)
    for (const auto& b : s) extent = std::max(extent, norm(a.centre_m - b.centre_m) + a.radius_m + b.radius_m);
  const double scale = largest_extent_m / extent;
  for (auto& m : s) {
    m.centre_m = m.centre_m * scale;
    m.radius_m *= scale;
  }
  return make_clump_template("corn_starch", std::move(s), cells_across);
}

}  // namespace plowshare::dem
