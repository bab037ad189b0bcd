#pragma once
// The files of a sweep directory: results.jsonl (the record, read back for resume and merge),
// results.csv (the same rows for spreadsheets and plots), best.json and the ranked table.
#include <filesystem>
#include <string>
#include <vector>

#include "scoretrack/sweep/rank_metric.hpp"
#include "scoretrack/sweep/sweep_row.hpp"

namespace scoretrack::sweep {

inline constexpr const char* kResultsJsonl = "results.jsonl";
inline constexpr const char* kResultsCsv = "results.csv";
inline constexpr const char* kBestConfig = "best.json";

// Rows of DIR/results.jsonl; none if the file does not exist. Throws InputError (file, line) otherwise.
std::vector<SweepRow> read_results(const std::filesystem::path& dir);

// Rows by grid index; rows with the same config (config_key) are kept once, the first seen.
std::vector<SweepRow> merge_rows(std::vector<SweepRow> rows);

// Writes DIR/results.jsonl and DIR/results.csv atomically, rows ordered by grid index. The CSV has the
// extra-metrics columns when any row has extra metrics (so a sweep without them writes what it always did).
void write_results(const std::filesystem::path& dir, const std::vector<SweepRow>& rows);

// Row positions best first by `metric` (NaN last, as are rows without the extra metrics of an extra
// metric; ties by grid index).
std::vector<std::size_t> rank_rows(const std::vector<SweepRow>& rows, const RankMetric& metric);

// The top `count` rows as an aligned text table: rank, index, parameters, amota, amotp, mota, recall, ids
// (and `metric` if it is none of these).
std::string ranked_table(const std::vector<SweepRow>& rows, const RankMetric& metric, std::size_t count = 10);

// Parameter names over all rows in first-seen order (the CSV columns).
std::vector<std::string> parameter_names(const std::vector<SweepRow>& rows);

}  // namespace scoretrack::sweep
