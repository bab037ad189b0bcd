#include "scoretrack/tune/search_method.hpp"

#include <limits>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/tune/nlopt_search.hpp"

namespace scoretrack::tune {

SearchMethod search_method(const std::string& name, std::size_t max_rounds) {
  if (name == "coordinate") {
    return [max_rounds](const tracking::TrackerConfig& start, const Score& score,
                        const std::vector<SearchKey>& keys, const BatchEvaluator& evaluate,
                        const std::function<void(const SearchProgress&)>& progress) {
      return coordinate_search(start, score, keys, evaluate, max_rounds, progress);
    };
  }
  if (const auto method = nlopt_method(name)) {
    return [method = *method](const tracking::TrackerConfig& start, const Score& score,
                              const std::vector<SearchKey>& keys, const BatchEvaluator& evaluate,
                              const std::function<void(const SearchProgress&)>& progress) {
      return nlopt_search(start, score, keys, evaluate, method, std::numeric_limits<std::size_t>::max(),
                          progress);
    };
  }
  throw ConfigError("tune: --search must be coordinate, bobyqa, neldermead or sbplx, not '" + excerpt(name) +
                    "'");
}

}  // namespace scoretrack::tune
