#include "json_fields.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/io/json_parse.hpp"

namespace scoretrack::persist::detail {

nlohmann::json parse_json_text(const std::string& text, const std::string& file) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(file, "", "the file is empty");
  try {
    return io::parse_json(text, file, io::JsonKind::input);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file, "byte " + std::to_string(e.byte), std::string("malformed JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, "", std::string("malformed JSON: ") + e.what());
  }
}

const nlohmann::json& FieldReader::field(const nlohmann::json& obj, const char* key) const {
  if (!obj.is_object()) fail("expected a JSON object");
  const auto it = obj.find(key);
  if (it == obj.end()) fail(std::string("missing field '") + excerpt(key) + "'");
  return *it;
}

const nlohmann::json* FieldReader::optional_field(const nlohmann::json& obj, const char* key) const {
  if (!obj.is_object()) fail("expected a JSON object");
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

double FieldReader::number(const nlohmann::json& value, const char* what) const {
  if (!value.is_number()) fail(std::string(what) + ": expected a number, got " + value.type_name());
  const double v = value.get<double>();
  if (!std::isfinite(v)) fail(std::string(what) + ": not a finite number");
  return v;
}

std::string FieldReader::string(const nlohmann::json& value, const char* what) const {
  if (!value.is_string()) fail(std::string(what) + ": expected a string, got " + value.type_name());
  return value.get<std::string>();
}

const nlohmann::json& FieldReader::array(const nlohmann::json& value, const char* what,
                                         std::size_t size) const {
  if (!value.is_array()) fail(std::string(what) + ": expected an array, got " + value.type_name());
  if (size != 0 && value.size() != size)
    fail(std::string(what) + ": expected " + std::to_string(size) + " elements, got " +
         std::to_string(value.size()));
  return value;
}

Eigen::Vector3d FieldReader::vector3(const nlohmann::json& value, const char* what) const {
  const auto& a = array(value, what, 3);
  return {number(a[0], what), number(a[1], what), number(a[2], what)};
}

}  // namespace scoretrack::persist::detail
