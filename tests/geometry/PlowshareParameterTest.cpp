// Refusals name the parameter and the allowed range; impossible designs are refused before a
// mesh is built.
#include <gtest/gtest.h>

#include "geometry/GeometryError.h"
#include "geometry/PlowshareBuilder.h"
#include "geometry/PlowshareParameterTable.h"

using namespace plowshare::geometry;

namespace {
std::string refusal(PlowshareParameters p, const std::vector<std::string>& assignments) {
  try {
    for (const auto& a : assignments) apply_plowshare_assignment(p, a);
    build_plowshare(p);
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PlowshareParameters, UnknownNameIsRefusedListingTheKnownOnes) {
  const auto msg = refusal(preset_parameters("original"), {"sweep_angle=35"});
  EXPECT_NE(msg.find("unknown plowshare parameter 'sweep_angle'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("sweep_angle_deg"), std::string::npos) << msg;
}

TEST(PlowshareParameters, OutOfRangeNamesTheRange) {
  const auto msg = refusal(preset_parameters("original"), {"sweep_angle_deg=85"});
  EXPECT_NE(msg.find("sweep_angle_deg = 85"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[0, 75] deg"), std::string::npos) << msg;
  EXPECT_NE(refusal(preset_parameters("original"), {"tilt_deg=abc"}).find("not a number"),
            std::string::npos);
  EXPECT_NE(refusal(preset_parameters("original"), {"rod_profile=round"}).find("rectangular | naca"),
            std::string::npos);
  EXPECT_NE(refusal(preset_parameters("original"), {"tilt_deg"}).find("expected name=value"),
            std::string::npos);
}

TEST(PlowshareParameters, LobeCuttingTheDrumWallIsRefused) {
  const auto msg = refusal(preset_parameters("variant1"), {"lobe_reach_m=0.012"});
  EXPECT_NE(msg.find("lobe_reach_m"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cut the drum wall"), std::string::npos) << msg;
  EXPECT_EQ(refusal(preset_parameters("variant1"), {"lobe_reach_m=0.008"}), "");
}

TEST(PlowshareParameters, RodLongerThanDrumRadiusIsRefused) {
  const auto msg = refusal(preset_parameters("original"), {"rod_length_m=0.3"});
  EXPECT_NE(msg.find("rod longer than the drum radius"), std::string::npos) << msg;
  const auto through = refusal(preset_parameters("original"), {"rod_length_m=0.21"});
  EXPECT_NE(through.find("pass through the blade's outer edge"), std::string::npos) << through;
  const auto short_rod = refusal(preset_parameters("original"), {"rod_length_m=0.1"});
  EXPECT_NE(short_rod.find("does not reach the wings"), std::string::npos) << short_rod;
}

TEST(PlowshareParameters, OtherImpossibleCombinations) {
  EXPECT_NE(refusal(preset_parameters("original"), {"rod_profile=naca", "rod_thickness_m=0.02",
                                                    "rod_chord_m=0.03"})
                .find("thicker than 40%"),
            std::string::npos);
  EXPECT_NE(refusal(preset_parameters("variant1"), {"lobe_sweep_deg=20"})
                .find("at least as much as the wing"),
            std::string::npos);
  // An outward lobe on a strongly tapered wing must reach out further than it drops.
  EXPECT_NE(refusal(preset_parameters("variant1"), {"top_width_ratio=0.2", "lobe_axial_spread_m=0.005",
                                                    "lobe_reach_m=0.008", "lobe_sweep_deg=60"})
                .find("folds back over the tapered wing"),
            std::string::npos);
  // A lobe lying almost along the motion cannot be thickened into a valid solid.
  EXPECT_NE(refusal(preset_parameters("variant2"), {"top_width_ratio=0.2"}).find("direction of motion"),
            std::string::npos);
  EXPECT_NE(refusal(preset_parameters("original"), {"rear_width_ratio=0.06", "mesh_size_m=0.01"})
                .find("narrower than one mesh cell"),
            std::string::npos);
  EXPECT_NE(refusal(preset_parameters("original"), {"blade_height_m=0.2", "rear_extension_m=0.05"})
                .find("into the shaft"),
            std::string::npos);
}

TEST(PlowshareParameters, EveryParameterRoundTripsThroughText) {
  PlowshareParameters p = preset_parameters("variant2");
  PlowshareParameters q;
  for (const auto& spec : plowshare_parameter_specs()) {
    set_plowshare_parameter(q, spec.name, plowshare_parameter_value(p, spec.name));
    EXPECT_EQ(plowshare_parameter_value(q, spec.name), plowshare_parameter_value(p, spec.name))
        << spec.name;
    if (spec.kind == ParameterKind::number) {
      EXPECT_FALSE(spec.unit.empty()) << spec.name;
    }
  }
}
