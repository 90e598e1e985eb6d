#include "dem/ContactModelRegistry.h"

#include <gtest/gtest.h>

namespace plowshare::dem {

TEST(ContactModelRegistry, SelectsEveryRegisteredModelByName) {
  for (const auto& entry : contact_model_table()) {
    ContactModelSettings s;
    ASSERT_FALSE(select_contact_model(entry.slot, entry.name, s).has_value()) << entry.name;
    EXPECT_EQ(contact_model_name(entry.slot, s), entry.name);
  }
}

TEST(ContactModelRegistry, UnknownNameListsChoices) {
  ContactModelSettings s;
  const auto e = select_contact_model(ContactSlot::rolling, "sdf", s);
  ASSERT_TRUE(e.has_value());
  EXPECT_NE(e->find("constant_torque"), std::string::npos);
  EXPECT_NE(e->find("epsd"), std::string::npos);
}

TEST(ContactModelRegistry, LawPrecisionsGoByTheirInputNames) {
  for (const LawPrecision p : {LawPrecision::double_precision, LawPrecision::mixed, LawPrecision::single}) {
    LawPrecision read = p == LawPrecision::mixed ? LawPrecision::single : LawPrecision::mixed;
    ASSERT_FALSE(select_law_precision(law_precision_name(p), read).has_value()) << law_precision_name(p);
    EXPECT_EQ(read, p);
  }
  EXPECT_EQ(law_precision_name(LawPrecision::single), "float");
  LawPrecision unchanged = LawPrecision::mixed;
  const auto e = select_law_precision("half", unchanged);
  ASSERT_TRUE(e.has_value());
  EXPECT_NE(e->find("\"float\""), std::string::npos) << *e;
  EXPECT_NE(e->find("got \"half\""), std::string::npos) << *e;
  EXPECT_EQ(unchanged, LawPrecision::mixed);
}

TEST(ContactModelRegistry, RejectsFrictionWithoutNormalModel) {
  ContactModelSettings s;
  s.normal = NormalModel::none;
  EXPECT_TRUE(s.validate().has_value());
  s.damping = DampingModel::none;
  s.tangential = TangentialModel::none;
  s.rolling = RollingModel::none;
  EXPECT_FALSE(s.validate().has_value());
}

}  // namespace plowshare::dem
