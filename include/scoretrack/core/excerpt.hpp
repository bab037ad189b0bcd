#pragma once
// How error messages quote strings that come from the user's files and flags.
#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace scoretrack {

// A user-supplied string (token, class name, key, id, value) as error messages show it: at most
// `max_bytes` of it, cut at a UTF-8 character boundary and marked with its full length, with control
// characters escaped so that the message stays one line. Inputs are untrusted: a 10 MB token must not
// become a 10 MB message.
inline std::string excerpt(std::string_view s, std::size_t max_bytes = 64) {
  const bool cut = s.size() > max_bytes;
  std::size_t n = cut ? max_bytes : s.size();
  while (cut && n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;  // not inside a character
  std::string out;
  out.reserve(n + 32);
  for (const char c : s.substr(0, n)) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7F) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\x%02X", u);
      out += esc;
    } else {
      out.push_back(c);
    }
  }
  if (cut) out += "... (" + std::to_string(s.size()) + " bytes)";
  return out;
}

// The place "sample TOKEN" of an error message (every reader names a sample this way).
inline std::string sample_place(std::string_view token) {
  std::string out = "sample ";
  out += excerpt(token);
  return out;
}

// A user string in quotes, excerpted: 'TEXT'.
inline std::string in_quotes(std::string_view s) {
  std::string out = "'";
  out += excerpt(s);
  out += '\'';
  return out;
}

}  // namespace scoretrack
