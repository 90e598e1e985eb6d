#include <gtest/gtest.h>

#include <random>

#include "design/LateralTransport.h"

using namespace plowshare::design;

TEST(LateralTransport, PassDisplacementCountsOnlyEngagedParticles) {
  const std::vector<double> start = {0.10, 0.20, 0.30, 0.15};
  const std::vector<double> end = {0.13, 0.16, 0.30, 0.90};  // the last one was not touched
  const auto d = pass_axial_displacement(start, end, {1, 1, 1, 0});
  EXPECT_EQ(d.engaged_particles, 3);
  EXPECT_NEAR(d.mean_abs_axial_displacement_m, (0.03 + 0.04 + 0.0) / 3.0, 1e-15);
  EXPECT_THROW(pass_axial_displacement(start, end, {1, 1}), std::invalid_argument);
}

TEST(LateralTransport, RandomWalkGivesItsDiffusionCoefficient) {
  // Gaussian steps of variance 2 D dt: MSD = 2 D t exactly in expectation.
  const double D = 3e-4, dt = 0.01;
  std::mt19937 rng(7);
  std::normal_distribution<double> step(0.0, std::sqrt(2.0 * D * dt));
  std::vector<AxialSnapshot> snaps(200);
  std::vector<double> y(2000, 0.2);
  for (std::size_t k = 0; k < snaps.size(); ++k) {
    snaps[k].time_s = k * dt;
    snaps[k].axial_m = y;
    for (auto& v : y) v += step(rng);
  }
  const auto fit = axial_dispersion(snaps, 0.2);
  EXPECT_EQ(fit.lags, 20);
  EXPECT_NEAR(fit.coefficient_m2_s / D, 1.0, 0.05);
  EXPECT_NEAR(fit.intercept_m2, 0.0, 0.05 * 2 * D * 0.2);
  // A bed at rest does not disperse.
  for (auto& s : snaps) s.axial_m.assign(2000, 0.2);
  EXPECT_NEAR(axial_dispersion(snaps, 0.2).coefficient_m2_s, 0.0, 1e-15);
  EXPECT_THROW(axial_dispersion(snaps, 0.015), std::invalid_argument);
}
