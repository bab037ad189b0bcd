#pragma once
// How `eval --extra-metrics` reports HOTA and Identity: the "extra_metrics" object of metrics_summary.json
// (and of each scene in metrics_per_scene.json) and the rows printed after the devkit's table.
#include <string>

#include "scoretrack/eval/extra_metrics.hpp"

namespace scoretrack::eval {

// The 14 reported figures, in this order: hota, deta, assa, detre, detpr, assre, asspr, loca (means over
// alpha), idf1, idp, idr, idtp, idfp, idfn.
inline constexpr std::array<std::string_view, 14> kExtraMetricNames = {
    "hota", "deta", "assa", "detre", "detpr", "assre", "asspr",
    "loca", "idf1", "idp",  "idr",   "idtp",  "idfp",  "idfn"};
// The figure `k` of kExtraMetricNames.
double extra_metric_value(const HotaResult& hota, const IdentityResult& identity, std::size_t k);

// Appends the value of the "extra_metrics" key at nesting `level`: {"label_metrics": {name: {class: v}},
// "score_threshold": {class: th}, the 14 class means, "per_alpha": {...}} (NaN for classes without GT).
void append_extra_metrics_json(std::string& out, const ExtraMetrics& m, int level);
// The same for one scene (no per-alpha arrays).
void append_extra_scene_json(std::string& out, const ExtraSceneMetrics& m, int level);
// Rows per class and the mean, printed after the devkit's table; with scenes, one line per scene.
std::string format_extra_metrics_table(const ExtraMetrics& m);

}  // namespace scoretrack::eval
