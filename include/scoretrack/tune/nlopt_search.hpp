#pragma once
// The alternative searches of `tune`: one of NLopt's derivative-free local optimisers on the overall
// score, every key of every written class one coordinate (log scale for multiplicative keys, bounded by
// the key's range, the first step its first factor or step). An NLopt objective is one number, so unlike
// coordinate_search these cannot keep per class what helped that class, and they evaluate one config at
// a time. Deterministic (the same evaluations give the same path); stops when the evaluator declines (the
// budget is spent) or after `max_evaluations`; never ends below `start`.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scoretrack/tune/coordinate_search.hpp"

namespace scoretrack::tune {

enum class NloptMethod { bobyqa, neldermead, sbplx };

// "bobyqa", "neldermead", "sbplx"; nullopt for any other name.
std::optional<NloptMethod> nlopt_method(std::string_view name);

SearchResult nlopt_search(const tracking::TrackerConfig& start, const Score& start_score,
                          const std::vector<SearchKey>& keys, const BatchEvaluator& evaluate,
                          NloptMethod method, std::size_t max_evaluations,
                          const std::function<void(const SearchProgress&)>& progress = {});

}  // namespace scoretrack::tune
