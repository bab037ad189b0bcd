// The submission reader's own string scanner (keys: sample tokens, top-level keys; the captured "meta")
// against nlohmann-json on the same texts: every valid JSON string is decoded the same, every invalid one
// is refused by both.
#include <gtest/gtest.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "scoretrack/core/error.hpp"
#include "scoretrack/io/submission_reader.hpp"
#include "test_files.hpp"

namespace scoretrack::io {
namespace {

using scoretrack::testing::TempDir;

std::string utf8(std::uint32_t cp) {
  std::string out;
  if (cp < 0x80) {
    out.push_back(static_cast<char>(cp));
  } else if (cp < 0x800) {
    out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else if (cp < 0x10000) {
    out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else {
    out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  }
  return out;
}

std::string u_escape(unsigned v, bool upper) {
  char buf[8];
  std::snprintf(buf, sizeof buf, upper ? "\\u%04X" : "\\u%04x", v);
  return buf;
}

// One code point as JSON string text, in one of the spellings RFC 8259 allows for it.
std::string spell(std::uint32_t cp, std::mt19937& rng) {
  const int how = static_cast<int>(rng() % 3);
  const bool upper = rng() % 2 == 0;
  if (cp >= 0x10000) {
    if (how == 0) return utf8(cp);
    const std::uint32_t v = cp - 0x10000;
    return u_escape(0xD800 + (v >> 10), upper) + u_escape(0xDC00 + (v & 0x3FF), upper);
  }
  const char* shorts = nullptr;
  switch (cp) {
    case '"':
      shorts = "\\\"";
      break;
    case '\\':
      shorts = "\\\\";
      break;
    case '/':
      shorts = "\\/";
      break;
    case '\b':
      shorts = "\\b";
      break;
    case '\f':
      shorts = "\\f";
      break;
    case '\n':
      shorts = "\\n";
      break;
    case '\r':
      shorts = "\\r";
      break;
    case '\t':
      shorts = "\\t";
      break;
    default:
      break;
  }
  const bool must_escape = cp < 0x20 || cp == '"' || cp == '\\';
  if (shorts && (how == 0 || must_escape) && !(cp == '/' && how == 2)) return shorts;
  if (must_escape || how == 1) return u_escape(cp, upper);
  return utf8(cp);
}

std::uint32_t random_code_point(std::mt19937& rng) {
  switch (rng() % 5) {
    case 0:
      return rng() % 0x80;  // ASCII, controls included
    case 1:
      return 0x80 + rng() % (0x800 - 0x80);  // two bytes
    case 2: {                                // three bytes, no surrogates
      const std::uint32_t cp = 0x800 + rng() % (0x10000 - 0x800 - 0x800);
      return cp >= 0xD800 ? cp + 0x800 : cp;
    }
    case 3:
      return 0x10000 + rng() % (0x110000 - 0x10000);  // four bytes (a surrogate pair escaped)
    default:
      return "\"\\/\b\f\n\r\t"[rng() % 8];
  }
}

TEST(JsonStringEscapes, KeysDecodeAsNlohmannDecodesThemOnRandomSpellings) {
  std::mt19937 rng(20261220);
  for (int file = 0; file < 40; ++file) {
    std::string text = "{";
    const int samples = 1 + static_cast<int>(rng() % 20);
    std::string results = "{";
    for (int i = 0; i < samples; ++i) {
      std::string key = "k";  // k<i>-...: distinct after decoding
      key += std::to_string(i);
      key += '-';
      const int len = static_cast<int>(rng() % 12);
      for (int c = 0; c < len; ++c) key += spell(random_code_point(rng), rng);
      results += i ? ", \"" : "\"";
      results += key;
      results += "\": []";
    }
    results += "}";
    std::string meta_key;
    for (int c = 0; c < 6; ++c) meta_key += spell(random_code_point(rng), rng);
    const std::string meta = "{\"" + meta_key + "\": \"" + meta_key + "\", \"use_lidar\": true}";
    text += "\"" + meta_key + "x\": [\"" + meta_key + "\"], \"results\": " + results + ", \"meta\": " + meta +
            "}";

    const nlohmann::json expected = nlohmann::json::parse(text);
    TempDir dir;
    const auto path = dir.write("d.json", text);
    SubmissionReader reader(path);
    std::set<std::string> tokens, expected_tokens;
    for (const auto& s : reader.samples()) tokens.insert(s.token);
    for (const auto& [k, v] : expected["results"].items()) expected_tokens.insert(k);
    EXPECT_EQ(tokens, expected_tokens) << text;
    ASSERT_TRUE(reader.meta_json().has_value());
    EXPECT_EQ(nlohmann::json::parse(*reader.meta_json()), expected["meta"]) << *reader.meta_json();
  }
}

TEST(JsonStringEscapes, APythonJsonDumpKeyWithNonAsciiEscapesIsRead) {
  // json.dump({"results": {"café": []}}) with ensure_ascii=True, Python's default.
  TempDir dir;
  const auto path =
      dir.write("d.json", R"({"results": {"caf\u00e9": [], "\ud83d\ude97": []}, "m\u00e9ta": 1})");
  SubmissionReader reader(path);
  ASSERT_EQ(reader.samples().size(), 2u);
  EXPECT_EQ(reader.samples()[0].token, "caf\xC3\xA9");
  EXPECT_EQ(reader.samples()[1].token, "\xF0\x9F\x9A\x97");
  EXPECT_NE(reader.find("caf\xC3\xA9"), nullptr);
}

TEST(JsonStringEscapes, InvalidStringsAreRefusedByBothWithAPlace) {
  const std::vector<std::string> bad = {
      R"("\ud800")", R"("\udc00x")", R"("\ud800\u0041")", R"("\ud800\n")",    R"("\x")",      R"("\u12G4")",
      "\"a\x01\"",   "\"\xC3\"",     "\"\xFF\"",          "\"\xED\xA0\x80\"", "\"\xC0\xAF\"", R"("\u00")",
  };
  for (const std::string& key : bad) {
    const std::string text = "{\"results\": {" + key + ": []}}";
    EXPECT_FALSE(nlohmann::json::accept(text)) << key;
    TempDir dir;
    const auto path = dir.write("d.json", text);
    try {
      SubmissionReader reader(path);
      ADD_FAILURE() << "accepted " << key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("byte "), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace scoretrack::io
