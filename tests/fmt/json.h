// A strict JSON reader for the tests of schemas/ and editors/ (RFC 8259; duplicate keys rejected).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace kse::testing {

/// A JSON value; objects keep their keys in file order.
struct Json {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  Type type = Type::kNull;
  bool boolean = false;
  double number = 0;
  bool integer = false;  // a number written without fraction or exponent
  std::string string;
  std::vector<Json> items;
  std::vector<std::pair<std::string, Json>> members;

  /// The member `key` of an object, or nullptr.
  const Json* Find(const std::string& key) const {
    for (const auto& [k, v] : members) {
      if (k == key) return &v;
    }
    return nullptr;
  }
};

/// Parses `text`; on failure returns false and sets `error` to "offset N: what".
inline bool ParseJson(const std::string& text, Json& out, std::string& error) {
  struct Parser {
    const std::string& s;
    size_t i = 0;
    std::string error;

    bool Fail(const std::string& what) {
      if (error.empty()) error = "offset " + std::to_string(i) + ": " + what;
      return false;
    }
    void Blanks() {
      while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
    }
    bool Literal(const char* word) {
      const std::string w(word);
      if (s.compare(i, w.size(), w) != 0) return Fail("expected " + w);
      i += w.size();
      return true;
    }
    static void Utf8(uint32_t cp, std::string& out) {
      if (cp < 0x80) {
        out += static_cast<char>(cp);
      } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
      } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
      } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
      }
    }
    bool Hex4(uint32_t& cp) {
      if (i + 4 > s.size()) return Fail("short \\u escape");
      cp = 0;
      for (int k = 0; k < 4; ++k) {
        const char c = s[i++];
        cp <<= 4;
        if (c >= '0' && c <= '9') {
          cp |= static_cast<uint32_t>(c - '0');
        } else if (c >= 'a' && c <= 'f') {
          cp |= static_cast<uint32_t>(c - 'a' + 10);
        } else if (c >= 'A' && c <= 'F') {
          cp |= static_cast<uint32_t>(c - 'A' + 10);
        } else {
          return Fail("bad \\u escape");
        }
      }
      return true;
    }
    bool String(std::string& out) {
      if (i >= s.size() || s[i] != '"') return Fail("expected a string");
      ++i;
      while (i < s.size() && s[i] != '"') {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (c < 0x20) return Fail("control character in a string");
        if (c != '\\') {
          out += s[i++];
          continue;
        }
        if (++i >= s.size()) return Fail("unfinished escape");
        const char e = s[i++];
        switch (e) {
          case '"': out += '"'; break;
          case '\\': out += '\\'; break;
          case '/': out += '/'; break;
          case 'b': out += '\b'; break;
          case 'f': out += '\f'; break;
          case 'n': out += '\n'; break;
          case 'r': out += '\r'; break;
          case 't': out += '\t'; break;
          case 'u': {
            uint32_t cp = 0;
            if (!Hex4(cp)) return false;
            if (cp >= 0xD800 && cp < 0xDC00) {
              uint32_t low = 0;
              if (s.compare(i, 2, "\\u") != 0) return Fail("lone high surrogate");
              i += 2;
              if (!Hex4(low) || low < 0xDC00 || low >= 0xE000) return Fail("bad low surrogate");
              cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
            }
            Utf8(cp, out);
            break;
          }
          default: return Fail(std::string("bad escape \\") + e);
        }
      }
      if (i >= s.size()) return Fail("unterminated string");
      ++i;
      return true;
    }
    bool Number(Json& out) {
      const size_t start = i;
      if (s[i] == '-') ++i;
      if (i < s.size() && s[i] == '0') {
        ++i;
      } else if (i < s.size() && s[i] >= '1' && s[i] <= '9') {
        while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
      } else {
        return Fail("bad number");
      }
      out.integer = true;
      if (i < s.size() && s[i] == '.') {
        out.integer = false;
        if (++i >= s.size() || s[i] < '0' || s[i] > '9') return Fail("bad fraction");
        while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
      }
      if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        out.integer = false;
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        if (i >= s.size() || s[i] < '0' || s[i] > '9') return Fail("bad exponent");
        while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
      }
      out.type = Json::Type::kNumber;
      out.number = std::stod(s.substr(start, i - start));
      return true;
    }
    bool Value(Json& out, int depth) {
      if (depth > 200) return Fail("nested too deeply");
      Blanks();
      if (i >= s.size()) return Fail("expected a value");
      const char c = s[i];
      if (c == '{') {
        out.type = Json::Type::kObject;
        ++i;
        Blanks();
        if (i < s.size() && s[i] == '}') {
          ++i;
          return true;
        }
        while (true) {
          Blanks();
          std::string key;
          if (!String(key)) return false;
          if (out.Find(key) != nullptr) return Fail("duplicate key '" + key + "'");
          Blanks();
          if (i >= s.size() || s[i] != ':') return Fail("expected ':'");
          ++i;
          Json value;
          if (!Value(value, depth + 1)) return false;
          out.members.emplace_back(std::move(key), std::move(value));
          Blanks();
          if (i < s.size() && s[i] == ',') {
            ++i;
            continue;
          }
          if (i < s.size() && s[i] == '}') {
            ++i;
            return true;
          }
          return Fail("expected ',' or '}'");
        }
      }
      if (c == '[') {
        out.type = Json::Type::kArray;
        ++i;
        Blanks();
        if (i < s.size() && s[i] == ']') {
          ++i;
          return true;
        }
        while (true) {
          Json value;
          if (!Value(value, depth + 1)) return false;
          out.items.push_back(std::move(value));
          Blanks();
          if (i < s.size() && s[i] == ',') {
            ++i;
            continue;
          }
          if (i < s.size() && s[i] == ']') {
            ++i;
            return true;
          }
          return Fail("expected ',' or ']'");
        }
      }
      if (c == '"') {
        out.type = Json::Type::kString;
        return String(out.string);
      }
      if (c == 't' || c == 'f') {
        out.type = Json::Type::kBool;
        out.boolean = c == 't';
        return Literal(c == 't' ? "true" : "false");
      }
      if (c == 'n') return Literal("null");
      return Number(out);
    }
  };
  Parser p{text, 0, ""};
  out = Json{};
  bool ok = p.Value(out, 0);
  if (ok) {
    p.Blanks();
    if (p.i != text.size()) ok = p.Fail("text after the value");
  }
  error = p.error;
  return ok;
}

}  // namespace kse::testing
