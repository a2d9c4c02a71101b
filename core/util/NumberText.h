#pragma once
// Numbers in messages and reports, independent of the locale (the GUI sets one).

#include <string>

namespace catenary {

// The shortest text that reads back as exactly `value` ("0.1", "250", "1e-06").
std::string formatNumber(double value);

// Fixed-point with `decimals` decimals ("12.50"); "n/a" for NaN (a value not computed).
std::string formatNumber(double value, int decimals);

} // namespace catenary
