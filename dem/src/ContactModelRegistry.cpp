#include "dem/ContactModelRegistry.h"

#include <array>

namespace plowshare::dem {
namespace {

constexpr std::array kTable{
    ContactModelEntry{ContactSlot::normal, "none", int(NormalModel::none), "no normal force", false,
                      false},
    ContactModelEntry{ContactSlot::normal, "hertz", int(NormalModel::hertz),
                      "Hertz elastic sphere contact", false, false},
    ContactModelEntry{ContactSlot::damping, "none", int(DampingModel::none), "no damping", false,
                      false},
    ContactModelEntry{ContactSlot::damping, "restitution_paper",
                      int(DampingModel::restitution_paper),
                      "DEM-Engine/LIGGGHTS beta = ln e / sqrt(ln^2 e + pi^2)", false, false},
    ContactModelEntry{ContactSlot::damping, "restitution_exact",
                      int(DampingModel::restitution_exact),
                      "damping solved so that a binary Hertz impact rebounds with e", false,
                      false},
    ContactModelEntry{ContactSlot::tangential, "none", int(TangentialModel::none),
                      "frictionless", false, false},
    ContactModelEntry{ContactSlot::tangential, "mindlin", int(TangentialModel::mindlin),
                      "Mindlin no-slip spring with history and Coulomb cap", true, false},
    ContactModelEntry{ContactSlot::rolling, "none", int(RollingModel::none),
                      "no rolling resistance", false, false},
    ContactModelEntry{ContactSlot::rolling, "constant_torque", int(RollingModel::constant_torque),
                      "DEM-Engine constant directional torque Crr |F_n| at the contact point",
                      false, false},
    ContactModelEntry{ContactSlot::rolling, "epsd", int(RollingModel::epsd),
                      "elastic-plastic rolling spring capped at Crr R* |F_n|", false, true},
    ContactModelEntry{ContactSlot::rolling, "cdt", int(RollingModel::cdt),
                      "LIGGGHTS cdt: couple Crr F_elastic R* (R at walls) against the relative spin", false,
                      false},
    ContactModelEntry{ContactSlot::cohesion, "none", int(CohesionModel::none), "no cohesion",
                      false, false},
};

int slot_value(ContactSlot slot, const ContactModelSettings& s) {
  switch (slot) {
    case ContactSlot::normal: return int(s.normal);
    case ContactSlot::damping: return int(s.damping);
    case ContactSlot::tangential: return int(s.tangential);
    case ContactSlot::rolling: return int(s.rolling);
    case ContactSlot::cohesion: return int(s.cohesion);
  }
  return 0;
}

}  // namespace

std::span<const ContactModelEntry> contact_model_table() { return kTable; }

std::string_view slot_name(ContactSlot slot) {
  switch (slot) {
    case ContactSlot::normal: return "normal";
    case ContactSlot::damping: return "damping";
    case ContactSlot::tangential: return "tangential";
    case ContactSlot::rolling: return "rolling";
    case ContactSlot::cohesion: return "cohesion";
  }
  return "?";
}

ErrorText select_contact_model(ContactSlot slot, std::string_view name,
                               ContactModelSettings& settings) {
  std::string choices;
  for (const auto& e : kTable) {
    if (e.slot != slot) continue;
    if (e.name == name) {
      switch (slot) {
        case ContactSlot::normal: settings.normal = NormalModel(e.value); break;
        case ContactSlot::damping: settings.damping = DampingModel(e.value); break;
        case ContactSlot::tangential: settings.tangential = TangentialModel(e.value); break;
        case ContactSlot::rolling: settings.rolling = RollingModel(e.value); break;
        case ContactSlot::cohesion: settings.cohesion = CohesionModel(e.value); break;
      }
      return std::nullopt;
    }
    if (!choices.empty()) choices += ", ";
    choices += e.name;
  }
  return "unknown " + std::string(slot_name(slot)) + " model '" + std::string(name) +
         "' (choices: " + choices + ")";
}

std::string_view contact_model_name(ContactSlot slot, const ContactModelSettings& settings) {
  const int v = slot_value(slot, settings);
  for (const auto& e : kTable)
    if (e.slot == slot && e.value == v) return e.name;
  return "?";
}

namespace {
struct PrecisionName {
  LawPrecision precision;
  std::string_view name;
};
constexpr PrecisionName kPrecisionNames[] = {
    {LawPrecision::double_precision, "double"}, {LawPrecision::mixed, "mixed"}, {LawPrecision::single, "float"}};
}  // namespace

ErrorText select_law_precision(std::string_view name, LawPrecision& precision) {
  for (const auto& e : kPrecisionNames) {
    if (e.name == name) {
      precision = e.precision;
      return std::nullopt;
    }
  }
  return "expected \"double\", \"mixed\" or \"float\", got \"" + std::string(name) + "\"";
}

std::string_view law_precision_name(LawPrecision precision) {
  for (const auto& e : kPrecisionNames)
    if (e.precision == precision) return e.name;
  return "?";
}

ErrorText EpsdRollingParams::validate() const {
  if (!(stiffness_factor > 0.0)) return "epsd stiffness_factor must be > 0";
  return std::nullopt;
}

ErrorText ContactModelSettings::validate() const {
  if (normal == NormalModel::none &&
      (damping != DampingModel::none || tangential != TangentialModel::none ||
       rolling != RollingModel::none))
    return "damping, tangential and rolling models scale with the normal contact: they need "
           "normal = hertz";
  if (auto e = constant_torque.validate()) return e;
  if (auto e = epsd.validate()) return e;
  return std::nullopt;
}

}  // namespace plowshare::dem
