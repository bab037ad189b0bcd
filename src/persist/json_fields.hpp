#pragma once
// Checked access to fields of a small nlohmann-json document; every failure is an InputError that names
// the file and the place (e.g. "sequence 'a' frame 3 detection 2: field 'box'"). Private to src/persist.
#include <Eigen/Core>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "scoretrack/core/error.hpp"

namespace scoretrack::persist::detail {

nlohmann::json parse_json_text(const std::string& text, const std::string& file);

class FieldReader {
 public:
  FieldReader(const std::string& file, std::string place) : file_(file), place_(std::move(place)) {}

  [[noreturn]] void fail(const std::string& what) const { throw InputError(file_, place_, what); }
  const std::string& place() const { return place_; }
  FieldReader at(const std::string& sub) const { return {file_, place_.empty() ? sub : place_ + " " + sub}; }

  const nlohmann::json& field(const nlohmann::json& obj, const char* key) const;
  const nlohmann::json* optional_field(const nlohmann::json& obj, const char* key) const;
  double number(const nlohmann::json& value, const char* what) const;
  std::string string(const nlohmann::json& value, const char* what) const;
  const nlohmann::json& array(const nlohmann::json& value, const char* what, std::size_t size) const;
  Eigen::Vector3d vector3(const nlohmann::json& value, const char* what) const;

 private:
  const std::string& file_;
  std::string place_;
};

}  // namespace scoretrack::persist::detail
