#pragma once
// nlohmann-json keeps the last of duplicate keys without a word ({"decay": 0.1, "decay": 0.9} is a
// config with decay 0.9). Every document read through nlohmann-json is parsed here instead, which
// refuses a key given twice in one object, naming the file, the key and the object it is in. (The
// simdjson readers of submissions refuse duplicates themselves.)
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"

namespace scoretrack::io {

// What a duplicate key is: bad parameters (configs, grids: ConfigError, exit 2) or bad input data
// (InputError, exit 3).
enum class JsonKind { config, input };

// nlohmann's parse (syntax errors still come out as nlohmann::json::parse_error, for the caller's own
// message with the byte offset) with duplicate keys, and numbers beyond double, refused as `kind` errors
// naming `file` and the key.
template <typename Json = nlohmann::json, typename Input>
Json parse_json(Input&& input, const std::string& file, JsonKind kind) {
  // The open objects and arrays, each with its place ("per_class.car", "layers[0]").
  struct Container {
    bool array = false;
    std::size_t elements = 0;  // of an array, so far
    std::string key;           // of an object, the last one read
    std::set<std::string> keys;
    std::string place;
  };
  std::vector<Container> open;
  const auto child_place = [&] {
    if (open.empty()) return std::string();
    auto& top = open.back();
    if (top.array) return concat(top.place, "[", std::to_string(top.elements++), "]");
    return top.place.empty() ? top.key : concat(top.place, ".", top.key);
  };
  typename Json::parser_callback_t check = [&](int, nlohmann::json::parse_event_t event, Json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if (event == Event::object_start || event == Event::array_start) {
      Container c;
      c.array = event == Event::array_start;
      c.place = child_place();
      open.push_back(std::move(c));
    } else if (event == Event::object_end || event == Event::array_end) {
      if (!open.empty()) open.pop_back();
    } else if (event == Event::value) {
      if (!open.empty() && open.back().array) ++open.back().elements;
    } else if (event == Event::key && !open.empty()) {
      auto& top = open.back();
      top.key = parsed.template get<std::string>();
      if (!top.keys.insert(top.key).second) {
        const std::string what = "key " + in_quotes(top.key) + " is given twice";
        if (kind == JsonKind::input) throw InputError(file, top.place, what);
        throw ConfigError(concat(file, ": ", top.place.empty() ? "" : top.place + ": ", what));
      }
    }
    return true;
  };
  try {
    return Json::parse(std::forward<Input>(input), check);
  } catch (const nlohmann::json::out_of_range&) {
    // A number beyond double (1e400): nlohmann gives no byte offset, but the key being read is known.
    std::string where;
    if (!open.empty())
      where = open.back().array || !open.back().key.empty() ? child_place() : open.back().place;
    const std::string what = "a number is out of range (beyond double precision)";
    if (kind == JsonKind::input) throw InputError(file, where, what);
    throw ConfigError(concat(file, ": ", where.empty() ? "" : where + ": ", what));
  }
}

}  // namespace scoretrack::io
