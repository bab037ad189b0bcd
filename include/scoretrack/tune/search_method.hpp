#pragma once
// The search of `tune`'s stage 3, chosen by name: each method is a file of its own (coordinate_search,
// nlopt_search) behind this one signature, so a new method is a new file and a name here.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "scoretrack/tune/coordinate_search.hpp"

namespace scoretrack::tune {

using SearchMethod = std::function<SearchResult(
    const tracking::TrackerConfig& start, const Score& start_score, const std::vector<SearchKey>& keys,
    const BatchEvaluator& evaluate, const std::function<void(const SearchProgress&)>& progress)>;

// "coordinate" (at most `max_rounds` rounds), "bobyqa", "neldermead" or "sbplx" (NLopt, until the
// evaluator declines); ConfigError naming the methods for any other name.
SearchMethod search_method(const std::string& name, std::size_t max_rounds);

}  // namespace scoretrack::tune
