#include "scoretrack/sweep/results_files.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <unordered_set>

#include "scoretrack/core/error.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/json_parse.hpp"

namespace scoretrack::sweep {

std::vector<SweepRow> read_results(const std::filesystem::path& dir) {
  const auto path = dir / kResultsJsonl;
  std::vector<SweepRow> rows;
  if (!std::filesystem::exists(path)) return rows;
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "", "cannot open");
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    nlohmann::ordered_json j;  // ordered: the parameter columns keep the grid's axis order
    try {
      j = io::parse_json<nlohmann::ordered_json>(line, path.string() + ": line " + std::to_string(n),
                                                 io::JsonKind::input);
    } catch (const nlohmann::json::parse_error& e) {
      throw InputError(path.string(), "line " + std::to_string(n),
                       "malformed JSON at column " + std::to_string(e.byte));
    } catch (const nlohmann::json::exception&) {  // out_of_range: a number beyond double's range
      throw InputError(path.string(), "line " + std::to_string(n), "a number is out of range");
    }
    rows.push_back(row_from_json(j, path.string(), "line " + std::to_string(n)));
  }
  return rows;
}

std::vector<SweepRow> merge_rows(std::vector<SweepRow> rows) {
  std::stable_sort(rows.begin(), rows.end(),
                   [](const SweepRow& a, const SweepRow& b) { return a.index < b.index; });
  std::unordered_set<std::string> seen;
  std::vector<SweepRow> out;
  out.reserve(rows.size());
  for (auto& r : rows) {
    if (seen.insert(config_key(r.config)).second) out.push_back(std::move(r));
  }
  return out;
}

std::vector<std::string> parameter_names(const std::vector<SweepRow>& rows) {
  std::vector<std::string> names;
  for (const auto& r : rows) {
    for (const auto& [name, value] : r.params) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  return names;
}

void write_results(const std::filesystem::path& dir, const std::vector<SweepRow>& unordered) {
  std::vector<const SweepRow*> rows;
  for (const auto& r : unordered) rows.push_back(&r);
  std::stable_sort(rows.begin(), rows.end(),
                   [](const SweepRow* a, const SweepRow* b) { return a->index < b->index; });
  std::filesystem::create_directories(dir);
  {
    io::AtomicFile jsonl(dir / kResultsJsonl);
    for (const auto* r : rows) jsonl.write(to_jsonl_line(*r));
    jsonl.commit();
  }
  const auto names = parameter_names(unordered);
  const bool extra =
      std::any_of(rows.begin(), rows.end(), [](const SweepRow* r) { return r->extra.has_value(); });
  io::AtomicFile csv(dir / kResultsCsv);
  csv.write(csv_header(names, extra));
  for (const auto* r : rows) csv.write(csv_line(*r, names, extra));
  csv.commit();
}

std::vector<std::size_t> rank_rows(const std::vector<SweepRow>& rows, const RankMetric& metric) {
  std::vector<std::size_t> order(rows.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const bool higher = metric.higher_is_better();
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double va = metric.value(rows[a]), vb = metric.value(rows[b]);
    if (std::isnan(va) != std::isnan(vb)) return std::isnan(vb);
    if (!std::isnan(va) && va != vb) return higher ? va > vb : va < vb;
    return rows[a].index < rows[b].index;
  });
  return order;
}

std::string ranked_table(const std::vector<SweepRow>& rows, const RankMetric& metric, std::size_t count) {
  const auto order = rank_rows(rows, metric);
  const auto names = parameter_names(rows);
  using eval::Metric;
  const Metric shown[] = {Metric::amota, Metric::amotp, Metric::mota, Metric::recall, Metric::ids};
  std::vector<std::vector<std::string>> cells;
  std::vector<std::string> header = {"rank", "index"};
  header.insert(header.end(), names.begin(), names.end());
  for (const auto m : shown) header.emplace_back(eval::metric_name(m));
  if (std::find(std::begin(shown), std::end(shown), metric) == std::end(shown)) {
    header.emplace_back(metric.name());
  }
  cells.push_back(header);
  for (std::size_t k = 0; k < std::min(count, order.size()); ++k) {
    const SweepRow& r = rows[order[k]];
    std::vector<std::string> line = {std::to_string(k + 1), std::to_string(r.index)};
    for (const auto& n : names) {
      std::string v;
      for (const auto& [name, value] : r.params)
        if (name == n) v = value;
      line.push_back(v);
    }
    auto fmt = [](double v, bool integer) {
      if (std::isnan(v)) return std::string("nan");
      char buf[32];
      std::snprintf(buf, sizeof buf, integer ? "%.0f" : "%.4f", v);
      return std::string(buf);
    };
    for (const auto m : shown) line.push_back(fmt(r.metric(m), m == Metric::ids));
    if (header.size() > line.size()) line.push_back(fmt(metric.value(r), false));
    cells.push_back(line);
  }
  std::vector<std::size_t> width(header.size(), 0);
  for (const auto& line : cells)
    for (std::size_t i = 0; i < line.size(); ++i) width[i] = std::max(width[i], line[i].size());
  std::string out;
  for (const auto& line : cells) {
    for (std::size_t i = 0; i < line.size(); ++i) {
      out += line[i];
      if (i + 1 < line.size()) out += std::string(width[i] - line[i].size() + 2, ' ');
    }
    out += "\n";
  }
  return out;
}

}  // namespace scoretrack::sweep
