#include "scoretrack/tracking/score_model.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/input_file.hpp"
#include "scoretrack/io/json_parse.hpp"

namespace scoretrack::tracking {
namespace {

constexpr const char* kFormat = "scoretrack-score-model";

[[noreturn]] void bad_model(const std::string& source, const std::string& place, const std::string& what) {
  throw ConfigError(source + ": " + place + ": " + what);
}

struct ActivationName {
  Activation activation;
  const char* name;
};
constexpr ActivationName kActivations[] = {{Activation::identity, "identity"},
                                           {Activation::relu, "relu"},
                                           {Activation::leaky_relu, "leaky_relu"},
                                           {Activation::tanh, "tanh"},
                                           {Activation::sigmoid, "sigmoid"}};

const char* activation_name(Activation a) {
  for (const auto& e : kActivations) {
    if (e.activation == a) return e.name;
  }
  return "identity";
}

int size_field(const nlohmann::json& layer, const char* key, const std::string& source,
               const std::string& place) {
  const auto it = layer.find(key);
  if (it == layer.end()) bad_model(source, place, std::string("missing \"") + key + "\"");
  if (!it->is_number_integer() || it->get<long long>() < 1 || it->get<long long>() > 100000)
    bad_model(source, place + "." + key, "expected an integer in [1, 100000]");
  return it->get<int>();
}

float finite_float(const nlohmann::json& v, const std::string& source, const std::string& place) {
  if (!v.is_number()) bad_model(source, place, "expected a number");
  const double d = v.get<double>();
  const auto f = static_cast<float>(d);
  if (!std::isfinite(d) || !std::isfinite(f)) bad_model(source, place, "not a finite float32 number");
  return f;
}

DenseLayer layer_from_json(const nlohmann::json& j, const std::string& source, const std::string& place) {
  if (!j.is_object()) bad_model(source, place, "expected an object");
  for (const auto& [key, unused] : j.items()) {
    if (key != "in" && key != "out" && key != "weight" && key != "bias" && key != "activation" &&
        key != "negative_slope")
      bad_model(source, place, "unknown key \"" + excerpt(key) + "\"");
  }
  DenseLayer l;
  l.in = size_field(j, "in", source, place);
  l.out = size_field(j, "out", source, place);
  const auto w = j.find("weight");
  if (w == j.end()) bad_model(source, place, "missing \"weight\"");
  if (!w->is_array() || w->size() != static_cast<std::size_t>(l.out))
    bad_model(source, place + ".weight", "expected " + std::to_string(l.out) + " rows (out)");
  l.weight.reserve(static_cast<std::size_t>(l.in) * static_cast<std::size_t>(l.out));
  for (std::size_t r = 0; r < w->size(); ++r) {
    const auto& row = (*w)[r];
    const std::string row_place = place + ".weight[" + std::to_string(r) + "]";
    if (!row.is_array() || row.size() != static_cast<std::size_t>(l.in))
      bad_model(source, row_place, "expected " + std::to_string(l.in) + " numbers (in)");
    for (std::size_t c = 0; c < row.size(); ++c)
      l.weight.push_back(finite_float(row[c], source, row_place + "[" + std::to_string(c) + "]"));
  }
  const auto b = j.find("bias");
  if (b == j.end()) bad_model(source, place, "missing \"bias\"");
  if (!b->is_array() || b->size() != static_cast<std::size_t>(l.out))
    bad_model(source, place + ".bias", "expected " + std::to_string(l.out) + " numbers (out)");
  for (std::size_t i = 0; i < b->size(); ++i)
    l.bias.push_back(finite_float((*b)[i], source, place + ".bias[" + std::to_string(i) + "]"));
  const auto a = j.find("activation");
  if (a != j.end()) {
    if (!a->is_string()) bad_model(source, place + ".activation", "expected a string");
    const auto name = a->get<std::string>();
    const auto e = std::find_if(std::begin(kActivations), std::end(kActivations),
                                [&](const ActivationName& x) { return name == x.name; });
    if (e == std::end(kActivations))
      bad_model(source, place + ".activation",
                "unknown activation \"" + excerpt(name) + "\" (identity, relu, leaky_relu, tanh, sigmoid)");
    l.activation = e->activation;
  }
  if (const auto s = j.find("negative_slope"); s != j.end()) {
    if (l.activation != Activation::leaky_relu)
      bad_model(source, place + ".negative_slope", "only for the leaky_relu activation");
    l.negative_slope = finite_float(*s, source, place + ".negative_slope");
  }
  return l;
}

float activate(const DenseLayer& l, float x) {
  switch (l.activation) {
    case Activation::identity:
      return x;
    case Activation::relu:
      return x > 0.0f ? x : 0.0f;
    case Activation::leaky_relu:
      return x > 0.0f ? x : x * l.negative_slope;
    // In double, rounded once: the float32 result does not depend on a libm's float functions (a NumPy
    // re-implementation gets the same bits), and is within an ulp of torch's.
    case Activation::tanh:
      return static_cast<float>(std::tanh(static_cast<double>(x)));
    case Activation::sigmoid:
      return static_cast<float>(1.0 / (1.0 + std::exp(-static_cast<double>(x))));
  }
  return x;
}

// The constructors' errors re-worded with the file's name in place of the generic source.
template <typename Make>
ScoreModel with_source(const std::string& source, Make&& make) {
  try {
    return make();
  } catch (const ConfigError& e) {
    std::string what = e.what();
    const std::string generic = "score model: ";
    if (what.starts_with(generic)) what = what.substr(generic.size());
    throw ConfigError(source + ": " + what);
  }
}

}  // namespace

ScoreModel::ScoreModel(std::vector<DenseLayer> layers) : layers_(std::move(layers)) {
  const std::string source = "score model";
  if (layers_.empty()) bad_model(source, "layers", "no layers");
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    const DenseLayer& l = layers_[i];
    const std::string place = "layers[" + std::to_string(i) + "]";
    const int expected_in = i == 0 ? 2 : layers_[i - 1].out;
    if (l.in != expected_in)
      bad_model(source, place,
                "takes " + std::to_string(l.in) + " inputs, expected " + std::to_string(expected_in));
    if (l.weight.size() != static_cast<std::size_t>(l.in) * static_cast<std::size_t>(l.out) ||
        l.bias.size() != static_cast<std::size_t>(l.out))
      bad_model(source, place, "weight or bias size does not match in x out");
    const auto finite = [](float v) { return std::isfinite(v); };
    if (!std::all_of(l.weight.begin(), l.weight.end(), finite) ||
        !std::all_of(l.bias.begin(), l.bias.end(), finite) || !std::isfinite(l.negative_slope))
      bad_model(source, place, "weights must be finite");
  }
  if (layers_.back().out != 1)
    bad_model(source, "layers[" + std::to_string(layers_.size() - 1) + "]",
              "gives " + std::to_string(layers_.back().out) + " outputs, expected 1");
  // The output becomes a tracklet score: only a sigmoid keeps it in [0, 1].
  if (layers_.back().activation != Activation::sigmoid)
    bad_model(source, "layers[" + std::to_string(layers_.size() - 1) + "].activation",
              std::string("the last layer must be \"sigmoid\" (scores are in [0, 1]), not \"") +
                  activation_name(layers_.back().activation) + "\"");
}

ScoreModel::ScoreModel(ScoreTable table) : table_(std::move(table)) {
  const std::string source = "score model";
  if (table_.bins < 1 || table_.bins > 10000)
    bad_model(source, "table.bins", "expected an integer in [1, 10000]");
  const auto n = static_cast<std::size_t>(table_.bins + 1);
  if (table_.values.size() != n * n)
    bad_model(source, "table.values", "expected (bins + 1) x (bins + 1) numbers");
  // Fractions of true positives, and tracklet scores once interpolated: in [0, 1] (NaN fails too).
  for (std::size_t k = 0; k < table_.values.size(); ++k) {
    if (!(table_.values[k] >= 0.0f && table_.values[k] <= 1.0f))
      bad_model(source, "table.values[" + std::to_string(k / n) + "][" + std::to_string(k % n) + "]",
                "must be in [0, 1]");
  }
}

ScoreModel ScoreModel::from_json(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) bad_model(source, "top level", "expected a JSON object");
  const auto f = j.find("format");
  if (f == j.end() || !f->is_string() || f->get<std::string>() != kFormat)
    bad_model(source, "format", std::string("expected \"") + kFormat + "\"");
  const auto v = j.find("version");
  if (v == j.end() || !v->is_number_integer() || v->get<long long>() != 1)
    bad_model(source, "version", "expected 1");
  // As inside a layer: a misspelt key ("tabel") must not be dropped silently.
  for (const auto& [key, unused] : j.items()) {
    if (key != "format" && key != "version" && key != "layers" && key != "table")
      bad_model(source, "top level", "unknown key \"" + excerpt(key) + "\" (format, version, layers, table)");
  }
  if (const auto t = j.find("table"); t != j.end()) {
    if (j.contains("layers")) bad_model(source, "table", "a model has layers or a table, not both");
    if (!t->is_object()) bad_model(source, "table", "expected an object");
    const auto b = t->find("bins");
    if (b == t->end() || !b->is_number_integer() || b->get<long long>() < 1 || b->get<long long>() > 10000)
      bad_model(source, "table.bins", "expected an integer in [1, 10000]");
    ScoreTable table;
    table.bins = b->get<int>();
    const auto n = static_cast<std::size_t>(table.bins + 1);
    const auto vs = t->find("values");
    if (vs == t->end() || !vs->is_array() || vs->size() != n)
      bad_model(source, "table.values", "expected " + std::to_string(n) + " rows");
    for (std::size_t r = 0; r < n; ++r) {
      const auto& row = (*vs)[r];
      const std::string place = "table.values[" + std::to_string(r) + "]";
      if (!row.is_array() || row.size() != n)
        bad_model(source, place, "expected " + std::to_string(n) + " numbers");
      for (std::size_t c = 0; c < n; ++c)
        table.values.push_back(finite_float(row[c], source, place + "[" + std::to_string(c) + "]"));
    }
    return with_source(source, [&] { return ScoreModel(std::move(table)); });
  }
  const auto ls = j.find("layers");
  if (ls == j.end() || !ls->is_array() || ls->empty())
    bad_model(source, "layers", "expected a non-empty array");
  std::vector<DenseLayer> layers;
  for (std::size_t i = 0; i < ls->size(); ++i)
    layers.push_back(layer_from_json((*ls)[i], source, "layers[" + std::to_string(i) + "]"));
  return with_source(source, [&] { return ScoreModel(std::move(layers)); });
}

ScoreModel ScoreModel::load(const std::string& path) {
  const std::string text = read_input_file(path, InputFileKind::config);
  nlohmann::json j;
  try {
    j = io::parse_json(text, path, io::JsonKind::config);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(path + ": malformed JSON at byte " + std::to_string(e.byte));
  } catch (const nlohmann::json::exception&) {
    throw ConfigError(path + ": a number is out of range");
  }
  return from_json(j, path);
}

nlohmann::json ScoreModel::to_json() const {
  if (layers_.empty()) {
    const auto n = static_cast<std::size_t>(table_.bins + 1);
    nlohmann::json values = nlohmann::json::array();
    for (std::size_t r = 0; r < n; ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (std::size_t c = 0; c < n; ++c) row.push_back(static_cast<double>(table_.values[r * n + c]));
      values.push_back(std::move(row));
    }
    return {{"format", kFormat},
            {"version", 1},
            {"table", {{"bins", table_.bins}, {"values", std::move(values)}}}};
  }
  nlohmann::json layers = nlohmann::json::array();
  for (const DenseLayer& l : layers_) {
    nlohmann::json weight = nlohmann::json::array();
    for (int r = 0; r < l.out; ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (int c = 0; c < l.in; ++c)
        row.push_back(static_cast<double>(l.weight[static_cast<std::size_t>(r * l.in + c)]));
      weight.push_back(std::move(row));
    }
    nlohmann::json bias = nlohmann::json::array();
    for (const float b : l.bias) bias.push_back(static_cast<double>(b));
    nlohmann::json jl = {{"in", l.in},
                         {"out", l.out},
                         {"weight", std::move(weight)},
                         {"bias", std::move(bias)},
                         {"activation", activation_name(l.activation)}};
    if (l.activation == Activation::leaky_relu) jl["negative_slope"] = static_cast<double>(l.negative_slope);
    layers.push_back(std::move(jl));
  }
  return {{"format", kFormat}, {"version", 1}, {"layers", std::move(layers)}};
}

float ScoreModel::score(double track_score, double detection_score) const {
  if (layers_.empty()) {
    const int b = table_.bins;
    const auto n = static_cast<std::size_t>(b + 1);
    const double u = std::clamp(static_cast<double>(static_cast<float>(track_score)), 0.0, 1.0) * b;
    const double v = std::clamp(static_cast<double>(static_cast<float>(detection_score)), 0.0, 1.0) * b;
    const int i = std::min(static_cast<int>(u), b - 1), j = std::min(static_cast<int>(v), b - 1);
    const double fu = u - i, fv = v - j;
    const auto at = [&](int r, int c) {
      return static_cast<double>(
          table_.values[static_cast<std::size_t>(r) * n + static_cast<std::size_t>(c)]);
    };
    return static_cast<float>((1 - fu) * ((1 - fv) * at(i, j) + fv * at(i, j + 1)) +
                              fu * ((1 - fv) * at(i + 1, j) + fv * at(i + 1, j + 1)));
  }
  std::vector<float> x{static_cast<float>(track_score), static_cast<float>(detection_score)};
  std::vector<float> y;
  for (const DenseLayer& l : layers_) {
    y.assign(static_cast<std::size_t>(l.out), 0.0f);
    for (int r = 0; r < l.out; ++r) {
      const float* w = l.weight.data() + static_cast<std::size_t>(r) * static_cast<std::size_t>(l.in);
      float acc = 0.0f;
      for (int c = 0; c < l.in; ++c) acc += w[c] * x[static_cast<std::size_t>(c)];
      // torch's Linear on one row: the product first, the bias added after.
      y[static_cast<std::size_t>(r)] = activate(l, acc + l.bias[static_cast<std::size_t>(r)]);
    }
    x.swap(y);
  }
  return x[0];
}

}  // namespace scoretrack::tracking
