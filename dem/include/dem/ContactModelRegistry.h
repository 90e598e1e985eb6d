#pragma once

#include <span>
#include <string>
#include <string_view>

#include "dem/ContactModelSettings.h"

namespace plowshare::dem {

enum class ContactSlot { normal, damping, tangential, rolling, cohesion };

// One row per model: a new model is one header of stateless functions plus one row here.
struct ContactModelEntry {
  ContactSlot slot;
  std::string_view name;
  int value;  // the enum value inside its slot
  std::string_view description;
  bool needs_tangential_history;
  bool needs_rolling_history;
};

std::span<const ContactModelEntry> contact_model_table();
std::string_view slot_name(ContactSlot slot);

// Sets the slot's enum in `settings` from an input keyword; returns an error naming the
// valid choices when the keyword is unknown.
ErrorText select_contact_model(ContactSlot slot, std::string_view name,
                               ContactModelSettings& settings);
std::string_view contact_model_name(ContactSlot slot, const ContactModelSettings& settings);

// The law's precision by its input keyword: "double", "mixed" or "float" (LawPrecision).
ErrorText select_law_precision(std::string_view name, LawPrecision& precision);
std::string_view law_precision_name(LawPrecision precision);

}  // namespace plowshare::dem
