// A JSON Schema (draft-07 subset) validator and a YAML -> JSON conversion, for the schema tests.
// It knows exactly the keywords schemas/ uses and reports any other one, so a schema cannot rely on
// a keyword this check would silently skip.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

#include "json.h"

namespace kse::testing {

/// A YAML node as the YAML language server sees it (core schema): quoted scalars are strings,
/// plain ones null, booleans, numbers or strings by their text.
inline Json FromYaml(const YAML::Node& node) {
  Json out;
  if (node.IsMap()) {
    out.type = Json::Type::kObject;
    for (const auto& entry : node) out.members.emplace_back(entry.first.Scalar(), FromYaml(entry.second));
  } else if (node.IsSequence()) {
    out.type = Json::Type::kArray;
    for (const auto& item : node) out.items.push_back(FromYaml(item));
  } else if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    static const std::regex kNull("~|null|Null|NULL|");
    static const std::regex kBool("true|True|TRUE|false|False|FALSE");
    static const std::regex kInt("[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+");
    static const std::regex kFloat(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?|[-+]?\.(inf|Inf|INF)|\.(nan|NaN|NAN))");
    if (node.Tag() == "!") {
      out.type = Json::Type::kString;
      out.string = s;
    } else if (std::regex_match(s, kNull)) {
      out.type = Json::Type::kNull;
    } else if (std::regex_match(s, kBool)) {
      out.type = Json::Type::kBool;
      out.boolean = s[0] == 't' || s[0] == 'T';
    } else if (std::regex_match(s, kInt) || std::regex_match(s, kFloat)) {
      out.type = Json::Type::kNumber;
      out.integer = std::regex_match(s, kInt);
      out.number = std::strtod(s.c_str(), nullptr);
    } else {
      out.type = Json::Type::kString;
      out.string = s;
    }
  }
  return out;
}

inline const char* TypeName(const Json& v) {
  switch (v.type) {
    case Json::Type::kNull: return "null";
    case Json::Type::kBool: return "boolean";
    case Json::Type::kNumber: return "number";
    case Json::Type::kString: return "string";
    case Json::Type::kArray: return "array";
    case Json::Type::kObject: return "object";
  }
  return "?";
}

inline bool Equal(const Json& a, const Json& b) {
  if (a.type != b.type) return false;
  switch (a.type) {
    case Json::Type::kNull: return true;
    case Json::Type::kBool: return a.boolean == b.boolean;
    case Json::Type::kNumber: return a.number == b.number;
    case Json::Type::kString: return a.string == b.string;
    case Json::Type::kArray:
      if (a.items.size() != b.items.size()) return false;
      for (size_t i = 0; i < a.items.size(); ++i) {
        if (!Equal(a.items[i], b.items[i])) return false;
      }
      return true;
    case Json::Type::kObject:
      if (a.members.size() != b.members.size()) return false;
      for (const auto& [k, v] : a.members) {
        const Json* o = b.Find(k);
        if (o == nullptr || !Equal(v, *o)) return false;
      }
      return true;
  }
  return false;
}

/// Validates `value` against `schema` (resolving `#/definitions/...` in `root`); appends one line
/// per problem to `errors`, prefixed by the value's path.
class SchemaChecker {
 public:
  explicit SchemaChecker(const Json& root) : root_(root) {}

  void Check(const Json& schema, const Json& value, const std::string& path, std::vector<std::string>& errors) const {
    for (const auto& [keyword, arg] : schema.members) {
      if (keyword == "$ref") {
        const Json* target = Resolve(arg.string);
        if (target == nullptr) {
          errors.push_back(path + ": unresolved $ref " + arg.string);
        } else {
          Check(*target, value, path, errors);
        }
      } else if (keyword == "type") {
        bool ok = false;
        auto matches = [&](const std::string& t) {
          return t == TypeName(value) || (t == "integer" && value.type == Json::Type::kNumber && value.integer);
        };
        if (arg.type == Json::Type::kString) ok = matches(arg.string);
        for (const Json& t : arg.items) ok = ok || matches(t.string);
        if (!ok) errors.push_back(path + ": expected type " + Text(arg) + ", found " + TypeName(value));
      } else if (keyword == "enum") {
        bool ok = false;
        for (const Json& option : arg.items) ok = ok || Equal(option, value);
        if (!ok) errors.push_back(path + ": not one of " + Text(arg));
      } else if (keyword == "pattern") {
        if (value.type == Json::Type::kString && !std::regex_search(value.string, std::regex(arg.string))) {
          errors.push_back(path + ": '" + value.string + "' does not match " + arg.string);
        }
      } else if (keyword == "minLength") {
        if (value.type == Json::Type::kString && value.string.size() < static_cast<size_t>(arg.number)) {
          errors.push_back(path + ": shorter than " + Text(arg));
        }
      } else if (keyword == "minimum" || keyword == "maximum") {
        const bool low = keyword == "minimum";
        if (value.type == Json::Type::kNumber && (low ? value.number < arg.number : value.number > arg.number)) {
          errors.push_back(path + ": " + (low ? "below " : "above ") + Text(arg));
        }
      } else if (keyword == "required") {
        for (const Json& key : arg.items) {
          if (value.type == Json::Type::kObject && value.Find(key.string) == nullptr) {
            errors.push_back(path + ": missing '" + key.string + "'");
          }
        }
      } else if (keyword == "properties" || keyword == "additionalProperties" || keyword == "propertyNames") {
        if (value.type == Json::Type::kObject) Members(schema, keyword, arg, value, path, errors);
      } else if (keyword == "items") {
        for (size_t i = 0; i < value.items.size(); ++i) Check(arg, value.items[i], path + "/" + std::to_string(i), errors);
      } else if (keyword == "anyOf" || keyword == "oneOf") {
        int matched = 0;
        for (const Json& option : arg.items) {
          std::vector<std::string> inner;
          Check(option, value, path, inner);
          if (inner.empty()) ++matched;
        }
        if (matched == 0 || (keyword == "oneOf" && matched > 1)) {
          errors.push_back(path + ": " + std::to_string(matched) + " alternatives of " + keyword + " match");
        }
      } else if (keyword == "not") {
        std::vector<std::string> inner;
        Check(arg, value, path, inner);
        if (inner.empty()) errors.push_back(path + ": matches a 'not' schema");
      } else if (keyword != "$schema" && keyword != "title" && keyword != "description" && keyword != "definitions" &&
                 keyword != "default" && keyword != "examples" && keyword != "$comment") {
        errors.push_back(path + ": the schema uses '" + keyword + "', which this check does not know");
      }
    }
  }

 private:
  void Members(const Json& schema, const std::string& keyword, const Json& arg, const Json& value,
               const std::string& path, std::vector<std::string>& errors) const {
    const Json* properties = schema.Find("properties");
    for (const auto& [key, member] : value.members) {
      const Json* declared = properties == nullptr ? nullptr : properties->Find(key);
      if (keyword == "properties" && declared != nullptr) Check(*declared, member, path + "/" + key, errors);
      if (keyword == "additionalProperties" && declared == nullptr) {
        if (arg.type == Json::Type::kBool && !arg.boolean) errors.push_back(path + ": unknown key '" + key + "'");
        if (arg.type == Json::Type::kObject) Check(arg, member, path + "/" + key, errors);
      }
      if (keyword == "propertyNames") {
        Json name;
        name.type = Json::Type::kString;
        name.string = key;
        Check(arg, name, path + "/" + key + " (key)", errors);
      }
    }
  }

  const Json* Resolve(const std::string& ref) const {
    const std::string prefix = "#/definitions/";
    if (ref.rfind(prefix, 0) != 0) return nullptr;
    const Json* definitions = root_.Find("definitions");
    return definitions == nullptr ? nullptr : definitions->Find(ref.substr(prefix.size()));
  }

  static std::string Text(const Json& v) {
    switch (v.type) {
      case Json::Type::kString: return "'" + v.string + "'";
      case Json::Type::kNumber: return std::to_string(v.number);
      case Json::Type::kArray: {
        std::string out = "[";
        for (const Json& i : v.items) out += (out.size() > 1 ? ", " : "") + Text(i);
        return out + "]";
      }
      default: return TypeName(v);
    }
  }

  const Json& root_;
};

}  // namespace kse::testing
