#include <algorithm>
#include <cmath>

#include "scoretrack/fusion/fusion_frame.hpp"

namespace scoretrack::fusion {

double speed_of(const Vec2& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1]);
}

void SpeedMedians::clear() {
  for (auto& s : speeds_) s.clear();
  medians_.fill(std::nullopt);
}

void SpeedMedians::add(ObjectClass cls, BoxAttribute attribute, double speed) {
  speeds_[key(cls, attribute)].push_back(speed);
}

void SpeedMedians::finish() {
  for (std::size_t k = 0; k < speeds_.size(); ++k) {
    auto& s = speeds_[k];
    if (s.empty()) continue;
    // numpy's median: the middle element, or the mean of the two middle ones.
    const std::size_t n = s.size();
    std::nth_element(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(n / 2), s.end());
    const double upper = s[n / 2];
    if (n % 2 == 1) {
      medians_[k] = upper;
    } else {
      const double lower = *std::max_element(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(n / 2));
      medians_[k] = (lower + upper) / 2.0;
    }
  }
}

std::optional<double> SpeedMedians::median(ObjectClass cls, BoxAttribute attribute) const {
  return medians_[key(cls, attribute)];
}

}  // namespace scoretrack::fusion
