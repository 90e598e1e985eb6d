#pragma once
// Every refusal of the geometry room: bad parameters, impossible designs, broken meshes.
// The message always names the parameter, file or place and what was expected.
#include <stdexcept>
#include <string>

namespace plowshare::geometry {

class GeometryError : public std::runtime_error {
 public:
  explicit GeometryError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace plowshare::geometry
