#include "scoretrack/eval/python_json.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace scoretrack::eval {

std::string python_float(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  std::string_view s(buf, static_cast<std::size_t>(r.ptr - buf));
  std::string out;
  if (s.front() == '-') {
    out.push_back('-');
    s.remove_prefix(1);
  }
  const auto e = s.find('e');
  std::string digits;
  for (const char c : s.substr(0, e))
    if (c != '.') digits.push_back(c);
  const int exp10 = std::atoi(std::string(s.substr(e + 1)).c_str());
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  const int decpt = exp10 + 1;  // position of the decimal point relative to the digits
  if (decpt <= -4 || decpt > 16) {
    out.push_back(digits[0]);
    if (digits.size() > 1) {
      out.push_back('.');
      out.append(digits, 1);
    }
    char ebuf[16];
    std::snprintf(ebuf, sizeof ebuf, "e%c%02d", exp10 < 0 ? '-' : '+', std::abs(exp10));
    out.append(ebuf);
  } else if (decpt <= 0) {
    out.append("0.");
    out.append(static_cast<std::size_t>(-decpt), '0');
    out.append(digits);
  } else if (static_cast<std::size_t>(decpt) >= digits.size()) {
    out.append(digits);
    out.append(static_cast<std::size_t>(decpt) - digits.size(), '0');
    out.append(".0");
  } else {
    out.append(digits, 0, static_cast<std::size_t>(decpt));
    out.push_back('.');
    out.append(digits, static_cast<std::size_t>(decpt));
  }
  return out;
}

void append_newline_indent(std::string& out, int level) {
  out.push_back('\n');
  out.append(static_cast<std::size_t>(2 * level), ' ');
}

void append_json_string(std::string& out, std::string_view s) {
  // Python's default ensure_ascii=True: non-ASCII bytes are escaped as \uXXXX of their code points.
  out.push_back('"');
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    switch (c) {
      case '"':
        out.append("\\\"");
        break;
      case '\\':
        out.append("\\\\");
        break;
      case '\n':
        out.append("\\n");
        break;
      case '\r':
        out.append("\\r");
        break;
      case '\t':
        out.append("\\t");
        break;
      case '\b':
        out.append("\\b");
        break;
      case '\f':
        out.append("\\f");
        break;
      default: {
        if (c >= 0x20 && c < 0x80) {
          out.push_back(static_cast<char>(c));
          break;
        }
        unsigned cp = c;
        int extra = 0;
        if (c >= 0xF0) {
          cp = c & 0x07;
          extra = 3;
        } else if (c >= 0xE0) {
          cp = c & 0x0F;
          extra = 2;
        } else if (c >= 0xC0) {
          cp = c & 0x1F;
          extra = 1;
        }
        for (int k = 0; k < extra && i + 1 < s.size(); ++k)
          cp = (cp << 6) | (static_cast<unsigned char>(s[++i]) & 0x3F);
        char buf[16];
        if (cp >= 0x10000) {
          cp -= 0x10000;
          std::snprintf(buf, sizeof buf, "\\u%04x\\u%04x", 0xD800 + (cp >> 10), 0xDC00 + (cp & 0x3FF));
        } else {
          std::snprintf(buf, sizeof buf, "\\u%04x", cp);
        }
        out.append(buf);
      }
    }
  }
  out.push_back('"');
}

void append_python_json(std::string& out, const nlohmann::ordered_json& j, int level) {
  using T = nlohmann::ordered_json::value_t;
  switch (j.type()) {
    case T::object: {
      if (j.empty()) {
        out.append("{}");
        return;
      }
      out.push_back('{');
      bool first = true;
      for (const auto& [key, value] : j.items()) {
        if (!first) out.push_back(',');
        first = false;
        append_newline_indent(out, level + 1);
        append_json_string(out, key);
        out.append(": ");
        append_python_json(out, value, level + 1);
      }
      append_newline_indent(out, level);
      out.push_back('}');
      return;
    }
    case T::array: {
      if (j.empty()) {
        out.append("[]");
        return;
      }
      out.push_back('[');
      bool first = true;
      for (const auto& value : j) {
        if (!first) out.push_back(',');
        first = false;
        append_newline_indent(out, level + 1);
        append_python_json(out, value, level + 1);
      }
      append_newline_indent(out, level);
      out.push_back(']');
      return;
    }
    case T::string:
      append_json_string(out, j.get_ref<const std::string&>());
      return;
    case T::boolean:
      out.append(j.get<bool>() ? "true" : "false");
      return;
    case T::null:
      out.append("null");
      return;
    case T::number_integer:
      out.append(std::to_string(j.get<std::int64_t>()));
      return;
    case T::number_unsigned:
      out.append(std::to_string(j.get<std::uint64_t>()));
      return;
    case T::number_float:
      out.append(python_float(j.get<double>()));
      return;
    default:
      out.append("null");
      return;
  }
}

}  // namespace scoretrack::eval
