#include "scoretrack/io/json_writer.hpp"

namespace scoretrack::io {

JsonWriter& JsonWriter::string(std::string_view s) {
  buf_.push_back('"');
  // Tokens and names never need escaping: copy them whole.
  bool plain = true;
  for (const char ch : s) plain &= ch != '"' && ch != '\\' && static_cast<unsigned char>(ch) >= 0x20;
  if (plain) {
    buf_.append(s);
    buf_.push_back('"');
    maybe_flush();
    return *this;
  }
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        buf_.append("\\\"");
        break;
      case '\\':
        buf_.append("\\\\");
        break;
      case '\n':
        buf_.append("\\n");
        break;
      case '\r':
        buf_.append("\\r");
        break;
      case '\t':
        buf_.append("\\t");
        break;
      case '\b':
        buf_.append("\\b");
        break;
      case '\f':
        buf_.append("\\f");
        break;
      default:
        if (c < 0x20) {
          static constexpr char kHex[] = "0123456789abcdef";
          buf_.append("\\u00");
          buf_.push_back(kHex[c >> 4]);
          buf_.push_back(kHex[c & 15]);
        } else {
          buf_.push_back(ch);
        }
    }
  }
  buf_.push_back('"');
  maybe_flush();
  return *this;
}

}  // namespace scoretrack::io
