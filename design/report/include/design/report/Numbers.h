#pragma once
// Numbers as a person reads them in a table: three significant digits, and a spread over
// revolutions written to the same last digit as its mean.
#include <string>

namespace plowshare::design::report {

// Three significant digits (fewer trailing zeros never: 180, 1.48, 0.0312); exponent form
// outside 1e-3 .. 1e6; "-" for a value that is not finite.
std::string significant(double value, int digits = 3);

// A tick label: as many decimals as the step between ticks needs (0, 90, 180; 0.25, 0.50).
std::string tick_label(double value, double step);

// "mean ± spread": the mean at three significant digits, the spread to the same last digit,
// or to its own first significant digit where that is finer (at most two more). Only the mean
// when the spread is not finite or count < 2 (one revolution has no spread).
std::string mean_and_spread(double mean, double spread, int count = 2);

}  // namespace plowshare::design::report
