#include "scoretrack/eval/ground_truth.hpp"

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"

namespace scoretrack::eval {

void GroundTruth::build_index() {
  index_.clear();
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    for (std::size_t k = 0; k < scenes[s].samples.size(); ++k) {
      const auto& token = scenes[s].samples[k].token;
      if (!index_.emplace(token, SampleRef{static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(k)})
               .second) {
        throw InputError("sample.json", sample_place(token), "sample appears in more than one scene chain");
      }
    }
  }
}

std::optional<SampleRef> GroundTruth::find(const std::string& token) const {
  const auto it = index_.find(token);
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

}  // namespace scoretrack::eval
