#pragma once
// The quiet NaN the metrics and tables write for "no value" (null in JSON, nan in numpy).
#include <limits>

namespace scoretrack {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace scoretrack
