// LoadAnnotations: yaml-cpp nodes -> kse::Annotations, every problem a diagnostic at a YAML position.
#include "parse/annotations_loader.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "model/suggest.h"
#include "parse/profile_loader.h"
#include "parse/trans_expr_parser.h"
#include "parse/yaml_document_check.h"
#include "parse/yaml_keys.h"

namespace kse {
namespace {

using Entry = std::pair<YAML::Node, YAML::Node>;

const std::vector<std::string> kTopKeys = {"framework", "types", "variables", "events", "roles", "transitions", "activities"};
const std::vector<std::string> kVariableKeys = {"type", "init", "doc"};
const std::vector<std::string> kEventKeys = {"fields", "doc"};
const std::vector<std::string> kActivityKeys = {"call", "header"};
const std::vector<std::string> kExpressionWords = {"true", "false", "raise", "TimeoutAction", "TimeoutCheck", "send", "_"};

bool IsIdentifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

// `ns::Function` or `::Function`: what an activity binding may call.
bool IsQualifiedName(const std::string& s) {
  size_t start = s.rfind("::", 0) == 0 ? 2 : 0;
  while (true) {
    const size_t next = s.find("::", start);
    if (!IsIdentifier(s.substr(start, next == std::string::npos ? std::string::npos : next - start))) return false;
    if (next == std::string::npos) return true;
    start = next + 2;
  }
}

// A header a generated file may include: relative, no `..`, nothing that could end the include.
bool IsSafeHeader(const std::string& s) {
  if (s.empty() || s[0] == '/' || s.find("..") != std::string::npos) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '/')) return false;
  }
  return true;
}

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

class Loader {
 public:
  Loader(const std::string& text, const std::string& file, DiagnosticSink& sink)
      : text_(text), file_(file), sink_(sink) {
    out_.file = file;
  }

  std::optional<Annotations> Run() {
    YAML::Node root;
    try {
      root = YAML::Load(text_);
    } catch (const YAML::DeepRecursion& e) {  // its own message is only "bad file"
      sink_.Error(At(e.mark), "invalid YAML: nested too deeply (yaml-cpp allows 2000 levels)");
      return std::nullopt;
    } catch (const YAML::ParserException& e) {
      sink_.Error(At(e.mark), "invalid YAML: " + e.msg + BracketHint(e.mark));
      return std::nullopt;
    }
    // Load() reads only the first document and drops tags: say so rather than build unguarded.
    CheckYamlDocument(text_, file_, sink_);
    if (root.IsNull()) return out_;
    if (!root.IsMap()) {
      sink_.Error(At(root.Mark()), "expected a mapping with the keys " + QuotedList(kTopKeys));
      return std::nullopt;
    }
    for (const Entry& e : Entries(root, kTopKeys)) {
      const std::string key = e.first.Scalar();
      if (key == "framework") Framework(e);
      if (key == "variables") ForEach(e.second, "variables", &Loader::Variable);
      if (key == "types" && !e.second.IsNull()) out_.types = ReadModelTypes(e.second, file_, sink_);
      if (key == "events") Events(e.second);
      if (key == "roles") ForEach(e.second, "roles", &Loader::Role);
      if (key == "transitions") ForEach(e.second, "transitions", &Loader::Transition);
      if (key == "activities") ForEach(e.second, "activities", &Loader::Activity);
    }
    return std::move(out_);
  }

 private:
  SourceRange At(const YAML::Mark& mark, int length = 1) const {
    if (mark.line < 0) return SourceRange{file_, {}, {}};
    return SourceRange{file_, {mark.line + 1, mark.column + 1}, {mark.line + 1, mark.column + 1 + length}};
  }
  /// Unquoted `key: [cond]/action` is the usual cause of a YAML error in this file: say so.
  std::string BracketHint(const YAML::Mark& mark) const {
    size_t start = static_cast<size_t>(std::max(0, mark.pos));
    start = std::min(start, text_.size());
    start = text_.rfind('\n', start == 0 ? 0 : start - 1);
    start = start == std::string::npos ? 0 : start + 1;
    const std::string line = text_.substr(start, text_.find('\n', start) - start);
    if (line.find(": [") == std::string::npos || line.find("->") == std::string::npos) return "";
    return "; quote transition expressions: YAML reads an unquoted '[' as the start of a list";
  }

  SourceRange KeyRange(const YAML::Node& key) const {
    return At(key.Mark(), static_cast<int>(key.IsScalar() ? key.Scalar().size() : 1));
  }
  char CharAt(const YAML::Mark& mark) const {
    return mark.pos >= 0 && static_cast<size_t>(mark.pos) < text_.size() ? text_[static_cast<size_t>(mark.pos)] : '\0';
  }

  /// The entries of a mapping, keys checked: scalars, listed in `allowed` (if non-empty), no duplicates.
  std::vector<Entry> Entries(const YAML::Node& map, const std::vector<std::string>& allowed) {
    std::vector<Entry> entries;
    MappingKeys seen;
    for (const auto& pair : map) {
      const YAML::Node key = pair.first;
      if (!key.IsScalar()) {
        sink_.Error(At(key.Mark()), "expected a string key");
        continue;
      }
      const std::string& name = key.Scalar();
      if (const std::string duplicate = seen.Add(name, key.Mark().line + 1); !duplicate.empty()) {
        sink_.Error(KeyRange(key), duplicate);
        continue;
      }
      if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        sink_.Error(KeyRange(key), "unknown key '" + name + "'" + DidYouMean(name, allowed) + " (expected " +
                                       QuotedList(allowed) + ")");
        continue;
      }
      entries.emplace_back(key, pair.second);
    }
    return entries;
  }

  void ForEach(const YAML::Node& section, const std::string& name, void (Loader::*handle)(const Entry&)) {
    if (section.IsNull()) return;
    if (!section.IsMap()) {
      sink_.Error(At(section.Mark()), "'" + name + "' must be a mapping");
      return;
    }
    for (const Entry& e : Entries(section, {})) (this->*handle)(e);
  }

  /// A scalar's text, or an error naming `what` when the node is a list or a mapping.
  std::optional<std::string> Scalar(const YAML::Node& node, const std::string& what) {
    if (node.IsScalar()) return node.Scalar();
    sink_.Error(At(node.Mark()), what + " must be a string, found a " + (node.IsMap() ? "mapping" : "list"));
    return std::nullopt;
  }

  bool CheckName(const YAML::Node& key, const std::string& what) {
    const std::string& name = key.Scalar();
    if (!IsIdentifier(name)) {
      sink_.Error(KeyRange(key), what + " name '" + name + "' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)");
      return false;
    }
    if (std::find(kExpressionWords.begin(), kExpressionWords.end(), name) != kExpressionWords.end()) {
      sink_.Error(KeyRange(key), what + " name '" + name + "' is reserved in transition expressions");
      return false;
    }
    return true;
  }

  void Framework(const Entry& e) {
    if (e.second.IsNull()) return;
    std::optional<std::string> name = Scalar(e.second, "'framework'");
    if (!name) return;
    if (!IsIdentifier(*name)) {
      sink_.Error(At(e.second.Mark()), "framework name '" + *name + "' is not an identifier");
      return;
    }
    out_.framework = *name;
    out_.framework_range = At(e.second.Mark(), static_cast<int>(name->size()));
  }

  void Variable(const Entry& e) {
    if (!CheckName(e.first, "variable")) return;
    kse::Variable v;
    v.name = e.first.Scalar();
    v.origin = KeyRange(e.first);
    YAML::Node type;
    YAML::Node init;
    bool has_type = false;
    if (e.second.IsScalar()) {
      type = e.second;
      has_type = true;
    } else if (e.second.IsMap()) {
      for (const Entry& field : Entries(e.second, kVariableKeys)) {
        const std::string key = field.first.Scalar();
        if (key == "type") {
          type = field.second;
          has_type = true;
        }
        if (key == "init") init = field.second;
        if (key == "doc") {
          if (std::optional<std::string> doc = Scalar(field.second, "'doc'")) v.doc = *doc;
        }
      }
    } else {
      sink_.Error(v.origin, "variable '" + v.name + "' needs a type: write '" + v.name +
                                ": TYPE' or a mapping with 'type', 'init' and 'doc'");
      return;
    }
    if (!has_type) {
      sink_.Error(v.origin, "variable '" + v.name + "' has no 'type'");
      return;
    }
    std::optional<std::string> type_name = Scalar(type, "a variable type");
    if (!type_name) return;
    if (!IsIdentifier(*type_name)) {
      sink_.Error(At(type.Mark(), static_cast<int>(type_name->size())),
                  "type '" + *type_name + "' of variable '" + v.name + "' is not a type name");
      return;
    }
    v.type = *type_name;
    if (init && !init.IsNull()) {
      std::optional<std::string> value = Scalar(init, "'init'");
      if (!value) return;
      v.init = Init(v, *value, At(init.Mark(), static_cast<int>(value->size())));
      if (!v.init) return;
    }
    out_.variables.push_back(std::move(v));
  }

  /// The C++ literal for an initial value, or nullopt after an error. Quoted numbers (`"0"`) are
  /// accepted: YAML users often quote every scalar.
  std::optional<std::string> Init(const kse::Variable& v, const std::string& value, const SourceRange& where) {
    const std::string bad = "initial value '" + value + "' of " + v.type + " variable '" + v.name + "'";
    if (v.type == "bool") {
      if (value == "true" || value == "false") return value;
      sink_.Error(where, bad + " must be true or false");
    } else if (v.type == "int") {
      char* end = nullptr;
      errno = 0;
      const long long n = std::strtoll(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0') {
        sink_.Error(where, bad + " is not an integer");
      } else if (errno == ERANGE || n < -2147483648LL || n > 2147483647LL) {
        sink_.Error(where, bad + " is out of range");
      } else {
        return std::to_string(n);
      }
    } else if (v.type == "double") {
      char* end = nullptr;
      errno = 0;
      const double d = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || value.find_first_of("xXnN") != std::string::npos) {
        sink_.Error(where, bad + " is not a number");
      } else if (errno == ERANGE || !std::isfinite(d)) {
        sink_.Error(where, bad + " is out of range");
      } else {
        return value;
      }
    } else if (v.type == "string") {
      Expr literal;
      literal.kind = Expr::Kind::kString;
      literal.text = value;
      return FormatExpr(literal);
    } else {
      sink_.Error(where, "'init' is allowed only for bool, int, double and string variables, not " + v.type);
    }
    return std::nullopt;
  }

  /// `name: ID`: a MessageHub role id (0..32767) that messages name as sender or receiver.
  void Role(const Entry& e) {
    if (!CheckName(e.first, "role")) return;
    std::optional<std::string> value = Scalar(e.second, "a role id");
    if (!value) return;
    char* end = nullptr;
    errno = 0;
    const long long id = std::strtoll(value->c_str(), &end, 10);
    if (value->empty() || *end != '\0' || errno == ERANGE || id < 0 || id > 32767) {
      sink_.Error(At(e.second.Mark(), static_cast<int>(value->size())),
                  "role '" + e.first.Scalar() + "' needs an id from 0 to 32767, found '" + *value + "'");
      return;
    }
    for (const RoleDecl& other : out_.roles) {
      if (other.id == static_cast<int>(id)) {
        sink_.Error(At(e.second.Mark(), static_cast<int>(value->size())),
                    "roles '" + other.name + "' and '" + e.first.Scalar() + "' have the same id " + *value);
        return;
      }
    }
    out_.roles.push_back(RoleDecl{e.first.Scalar(), static_cast<int>(id), KeyRange(e.first)});
  }

  void Events(const YAML::Node& section) {
    if (section.IsNull()) return;
    if (section.IsSequence()) {
      std::set<std::string> seen;
      for (const YAML::Node& item : section) {
        if (!item.IsScalar()) {
          sink_.Error(At(item.Mark()), "an event must be a name");
        } else if (!seen.insert(item.Scalar()).second) {
          sink_.Error(KeyRange(item), "duplicate event '" + item.Scalar() + "'");
        } else if (CheckName(item, "event")) {
          out_.events.push_back(EventDecl{item.Scalar(), {}, KeyRange(item)});
        }
      }
      return;
    }
    if (!section.IsMap()) {
      sink_.Error(At(section.Mark()), "'events' must be a list of names or a mapping");
      return;
    }
    for (const Entry& e : Entries(section, {})) {
      if (!CheckName(e.first, "event")) continue;
      EventDecl event{e.first.Scalar(), {}, KeyRange(e.first)};
      if (e.second.IsMap()) {
        for (const Entry& field : Entries(e.second, kEventKeys)) {
          if (field.first.Scalar() == "fields") Fields(field.second, event);
          if (field.first.Scalar() == "doc") Scalar(field.second, "'doc'");
        }
      } else if (!e.second.IsNull()) {
        sink_.Error(At(e.second.Mark()), "event '" + event.name + "' must be empty or a mapping with 'fields' and 'doc'");
        continue;
      }
      out_.events.push_back(std::move(event));
    }
  }

  void Fields(const YAML::Node& fields, EventDecl& event) {
    if (fields.IsNull()) return;
    if (!fields.IsMap()) {
      sink_.Error(At(fields.Mark()), "'fields' of event '" + event.name + "' must be a mapping name -> type");
      return;
    }
    for (const Entry& f : Entries(fields, {})) {
      if (!CheckName(f.first, "field")) continue;
      std::optional<std::string> type = Scalar(f.second, "a field type");
      if (!type) continue;
      if (!IsIdentifier(*type)) {
        sink_.Error(At(f.second.Mark()), "type '" + *type + "' of field '" + f.first.Scalar() + "' is not a type name");
        continue;
      }
      event.fields.emplace_back(f.first.Scalar(), *type);
    }
  }

  void Transition(const Entry& e) {
    TransitionAnnotation t;
    t.key = e.first.Scalar();
    t.key_range = KeyRange(e.first);
    if (!SplitTransitionKey(t.key, t.source_ref, t.target_ref, t.index)) {
      sink_.Error(t.key_range, "transition key '" + t.key + "' must be 'SOURCE -> TARGET', optionally followed by '#N'");
      return;
    }
    t.text_range = t.key_range;
    if (e.second.IsSequence()) {
      sink_.Error(At(e.second.Mark()), "the expression of '" + t.key +
                                           "' must be a string; quote it: YAML reads an unquoted '[' as a list");
      return;
    }
    if (e.second.IsMap()) {
      sink_.Error(At(e.second.Mark()), "the expression of '" + t.key + "' must be a string, found a mapping");
      return;
    }
    if (e.second.IsScalar()) {
      t.text = e.second.Scalar();
      t.text_range = TextStart(e.second.Mark());
    }
    t.expr = ParseTransExpr(t.text, t.text_range, sink_);
    out_.transitions.push_back(std::move(t));
  }

  /// Where a scalar's first character is: after the quote, or on the first line of a block scalar.
  SourceRange TextStart(const YAML::Mark& mark) const {
    SourceRange r = At(mark);
    const char c = CharAt(mark);
    if (c == '"' || c == '\'') {
      ++r.begin.column;
    } else if (c == '|' || c == '>') {
      const size_t eol = text_.find('\n', static_cast<size_t>(mark.pos));
      if (eol != std::string::npos) {
        const size_t first = text_.find_first_not_of(' ', eol + 1);
        r.begin.line += 1;
        r.begin.column = first == std::string::npos ? 1 : static_cast<int>(first - eol);
      }
    }
    r.end = r.begin;
    return r;
  }

  void Activity(const Entry& e) {
    if (!CheckName(e.first, "activity")) return;
    ActivityBinding b;
    b.state = e.first.Scalar();
    b.origin = KeyRange(e.first);
    if (e.second.IsNull()) {
      b.kind = ActivityBinding::Kind::kSkeleton;
    } else if (e.second.IsScalar()) {
      b.kind = ActivityBinding::Kind::kProfile;
      b.target = e.second.Scalar();
      if (!IsIdentifier(b.target)) {
        sink_.Error(At(e.second.Mark(), static_cast<int>(b.target.size())),
                    "activity '" + b.state + "': '" + b.target + "' is not a profile activity name");
        return;
      }
    } else if (e.second.IsMap()) {
      b.kind = ActivityBinding::Kind::kUser;
      for (const Entry& field : Entries(e.second, kActivityKeys)) {
        std::optional<std::string> value = Scalar(field.second, "'" + field.first.Scalar() + "'");
        if (!value) return;
        const SourceRange where = At(field.second.Mark(), static_cast<int>(value->size()));
        if (field.first.Scalar() == "call") {
          if (!IsQualifiedName(*value)) {
            sink_.Error(where, "activity '" + b.state + "': 'call' must be a C++ function name like 'ns::Function', found '" +
                                   *value + "'");
            return;
          }
          b.target = *value;
        } else {
          if (!IsSafeHeader(*value)) {
            sink_.Error(where, "activity '" + b.state + "': 'header' must be a relative path without '..', found '" +
                                   *value + "'");
            return;
          }
          b.header = *value;
        }
      }
      if (b.target.empty()) {
        sink_.Error(b.origin, "activity '" + b.state + "' binds user code but has no 'call'");
        return;
      }
    } else {
      sink_.Error(At(e.second.Mark()), "activity '" + b.state +
                                           "' must be a profile activity name or a mapping with 'call' and 'header'");
      return;
    }
    out_.activities.push_back(std::move(b));
  }

  const std::string& text_;
  std::string file_;
  DiagnosticSink& sink_;
  Annotations out_;
};

}  // namespace

bool IsBuiltinType(const std::string& type) {
  return type == "bool" || type == "int" || type == "double" || type == "string";
}

bool SplitTransitionKey(const std::string& key, std::string& source, std::string& target, int& index) {
  const size_t arrow = key.find("->");
  if (arrow == std::string::npos) return false;
  source = Trim(key.substr(0, arrow));
  std::string rest = Trim(key.substr(arrow + 2));
  index = 0;
  // ` #N` needs the blank: a repeated state's own name is `a#2`.
  const size_t blank = rest.find_last_of(" \t");
  const size_t hash = blank == std::string::npos || rest.compare(blank + 1, 1, "#") != 0 ? std::string::npos : blank + 1;
  if (hash != std::string::npos) {
    const std::string digits = Trim(rest.substr(hash + 1));
    if (digits.empty() || digits.size() > 6 || digits.find_first_not_of("0123456789") != std::string::npos) return false;
    index = std::atoi(digits.c_str());
    if (index < 1) return false;
    rest = Trim(rest.substr(0, hash));
  }
  target = rest;
  return !source.empty() && !target.empty() && target.find("->") == std::string::npos;
}

std::optional<Annotations> LoadAnnotations(const std::string& text, const std::string& display_name,
                                           DiagnosticSink& sink) {
  return Loader(text, display_name, sink).Run();
}

}  // namespace kse
