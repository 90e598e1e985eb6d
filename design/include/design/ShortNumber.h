#pragma once
// A number as the study's console lines print it: three significant digits unless a format is
// given.
#include <cstdio>
#include <string>

namespace plowshare::design {

inline std::string short_number(double v, const char* format = "%.3g") {
  char b[32];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

}  // namespace plowshare::design
