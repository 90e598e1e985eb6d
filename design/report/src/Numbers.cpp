#include "design/report/Numbers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace plowshare::design::report {
namespace {

// Decimal places that show `digits` significant digits of v (0 for values of `digits` or more
// integer digits).
int decimals_for(double v, int digits) {
  if (v == 0.0) return 0;
  const int exponent = int(std::floor(std::log10(std::fabs(v))));
  return std::max(0, digits - 1 - exponent);
}

bool exponent_form(double v) { return v != 0.0 && (std::fabs(v) < 1e-3 || std::fabs(v) >= 1e6); }

std::string fixed(double v, int decimals) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  std::string s = b;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);  // no "-0.0"
  return s;
}

}  // namespace

std::string significant(double value, int digits) {
  if (!std::isfinite(value)) return "-";
  if (exponent_form(value)) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*e", digits - 1, value);
    return b;
  }
  // Rounding can carry into a new digit (99.96 -> 100.0): count the digits of the rounded value.
  const int decimals = decimals_for(value, digits);
  const double rounded = std::stod(fixed(value, decimals));
  return fixed(value, decimals_for(rounded, digits) < decimals ? decimals_for(rounded, digits) : decimals);
}

std::string tick_label(double value, double step) {
  if (!std::isfinite(value)) return "-";
  if (!(step > 0.0) || !std::isfinite(step)) return significant(value);
  if (exponent_form(step) || exponent_form(value)) return significant(value);
  // The step's significant decimals: 0.25 needs two, 50 none.
  int decimals = 0;
  while (decimals < 6 && std::fabs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) > 1e-6)
    ++decimals;
  return fixed(value, decimals);
}

std::string mean_and_spread(double mean, double spread, int count) {
  if (!std::isfinite(mean)) return "-";
  if (count < 2 || !std::isfinite(spread)) return significant(mean);
  if (exponent_form(mean)) {
    char b[96];
    std::snprintf(b, sizeof b, "%.2e \u00b1 %.1e", mean, std::fabs(spread));
    return b;
  }
  const int mean_decimals = decimals_for(mean, 3);
  int decimals = mean_decimals;
  if (spread != 0.0) decimals = std::clamp(decimals_for(spread, 1), mean_decimals, mean_decimals + 2);
  return fixed(mean, decimals) + " \u00b1 " + fixed(std::fabs(spread), decimals);
}

}  // namespace plowshare::design::report
