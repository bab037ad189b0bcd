#pragma once
// JSON text as Python's json.dump(obj, f, indent=2) writes it: floats in repr() form (4.0, 1e-05),
// bare NaN / Infinity, separators "," and ": ", one item per line.
#include <nlohmann/json.hpp>
#include <string>

namespace scoretrack::eval {

// Python repr() of a float: shortest round-trip digits, ".0" on integral values, exponent form below
// 1e-4 and from 1e16 on; NaN, Infinity, -Infinity.
std::string python_float(double v);

// Appends `j` at nesting `level` (indent 2 per level). Numbers keep their JSON type: integers as
// integers, floats via python_float.
void append_python_json(std::string& out, const nlohmann::ordered_json& j, int level);

// Indentation helpers for hand-written layouts.
void append_newline_indent(std::string& out, int level);
void append_json_string(std::string& out, std::string_view s);

}  // namespace scoretrack::eval
