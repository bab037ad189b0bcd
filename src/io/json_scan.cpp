#include "scoretrack/io/json_scan.hpp"

#include <array>
#include <cstring>

namespace scoretrack::io {
namespace {

constexpr std::array<bool, 256> make_structural_table() {
  std::array<bool, 256> t{};
  t['['] = t[']'] = t['{'] = t['}'] = t['"'] = true;
  return t;
}
constexpr auto kStructural = make_structural_table();

}  // namespace

std::size_t ValueEndFinder::feed(const char* data, std::size_t size) {
  std::size_t i = 0;
  while (i < size) {
    if (in_string_) {
      if (escaped_) {
        escaped_ = false;
        ++i;
        continue;
      }
      // Strings are short (tokens, class names); memchr finds their end at memory speed.
      const char* quote = static_cast<const char*>(std::memchr(data + i, '"', size - i));
      const std::size_t stop = quote == nullptr ? size : static_cast<std::size_t>(quote - data);
      const char* back = static_cast<const char*>(std::memchr(data + i, '\\', stop - i));
      if (back != nullptr) {
        escaped_ = true;
        i = static_cast<std::size_t>(back - data) + 1;
        continue;
      }
      if (quote == nullptr) return npos;
      in_string_ = false;
      i = stop + 1;
      continue;
    }
    // Numbers and separators dominate the text; skip them four bytes at a time.
    while (i + 4 <= size && !(kStructural[static_cast<unsigned char>(data[i])] |
                              kStructural[static_cast<unsigned char>(data[i + 1])] |
                              kStructural[static_cast<unsigned char>(data[i + 2])] |
                              kStructural[static_cast<unsigned char>(data[i + 3])])) {
      i += 4;
    }
    while (i < size && !kStructural[static_cast<unsigned char>(data[i])]) ++i;
    if (i >= size) return npos;
    switch (data[i]) {
      case '"': in_string_ = true; break;
      case '[':
      case '{': ++depth_; break;
      default:
        if (--depth_ == 0) return i + 1;
    }
    ++i;
  }
  return npos;
}

}  // namespace scoretrack::io
