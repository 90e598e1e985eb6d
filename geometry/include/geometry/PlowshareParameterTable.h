#pragma once
// One table names every plowshare parameter with its unit, range and meaning. Setting a
// parameter by name (command line --set, study files) and validating a whole design both go
// through it, so every refusal names the parameter and the allowed range.
#include <string>
#include <vector>

#include "geometry/PlowshareParameters.h"

namespace plowshare::geometry {

enum class ParameterKind { number, boolean, choice };

struct ParameterSpec {
  std::string name;
  ParameterKind kind;
  std::string unit;  // "m", "deg", "1" (dimensionless), "" for booleans and choices
  double min_value;
  double max_value;
  std::vector<std::string> choices;
  std::string description;
};

const std::vector<ParameterSpec>& plowshare_parameter_specs();

// Sets one parameter from text ("0.3", "true", "naca"); throws GeometryError naming the
// parameter, the value and what was expected.
void set_plowshare_parameter(PlowshareParameters& p, const std::string& name,
                             const std::string& value_text);
// Parses "name=value".
void apply_plowshare_assignment(PlowshareParameters& p, const std::string& assignment);
// The current value of a parameter as text.
std::string plowshare_parameter_value(const PlowshareParameters& p, const std::string& name);
double plowshare_parameter_number(const PlowshareParameters& p, const std::string& name);

// Checks every range and every combination that cannot be built (a lobe that would cut the
// drum wall, a rod longer than the drum radius, ...). Throws GeometryError on the first problem.
void validate_plowshare_parameters(const PlowshareParameters& p);

}  // namespace plowshare::geometry
