// Profile reader: yaml-cpp nodes -> Profile, with file:line:col diagnostics for every problem.
#include "parse/profile_loader.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <utility>

#include "model/cpp_names.h"
#include "model/suggest.h"
#include "parse/file_reader.h"
#include "parse/yaml_keys.h"

namespace kse {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kBuiltinTypes = {"bool", "int", "double", "string"};

/// Converts yaml-cpp nodes into profile fields, reporting against one file.
class Reader {
 public:
  Reader(std::string file, DiagnosticSink& sink) : file_(std::move(file)), sink_(sink) {}

  SourceRange Range(const YAML::Node& node) const {
    SourceRange r;
    r.file = file_;
    const YAML::Mark m = node.Mark();
    if (m.line >= 0) {
      r.begin = {m.line + 1, m.column + 1};
      r.end = r.begin;
      if (node.IsScalar() && node.Scalar().find('\n') == std::string::npos) {
        r.end.column += static_cast<int>(node.Scalar().size());
      }
    }
    return r;
  }

  void Error(const YAML::Node& at, std::string message) { sink_.Error(Range(at), std::move(message)); }

  /// Checks `map` is a mapping whose keys are unique and among `allowed`; calls `each(key, value)`.
  bool Map(const YAML::Node& map, const std::string& what, const std::vector<std::string>& allowed,
           const std::function<void(const YAML::Node&, const YAML::Node&)>& each) {
    if (!map.IsMap()) {
      Error(map, what + " must be a mapping, found " + KindName(map));
      return false;
    }
    MappingKeys seen;
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>("");
      if (const std::string duplicate = seen.Add(key, kv.first.Mark().line + 1, what); !duplicate.empty()) {
        Error(kv.first, duplicate);
        continue;
      }
      if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        Error(kv.first, "unknown key '" + key + "' in " + what + DidYouMean(key, allowed));
        continue;
      }
      each(kv.first, kv.second);
    }
    return true;
  }

  /// Like Map, for a user-named map (any key) that keeps file order and rejects duplicates.
  bool NamedMap(const YAML::Node& map, const std::string& what,
                const std::function<void(const std::string&, const YAML::Node&, const YAML::Node&)>& each) {
    return Map(map, what, {}, [&](const YAML::Node& k, const YAML::Node& v) { each(k.as<std::string>(""), k, v); });
  }

  std::string String(const YAML::Node& node, const std::string& what) {
    if (!node.IsScalar()) {
      Error(node, what + " must be a string, found " + KindName(node));
      return "";
    }
    return node.Scalar();
  }

  std::string Line(const YAML::Node& node, const std::string& what) {
    std::string s = String(node, what);
    if (s.find('\n') != std::string::npos) {
      Error(node, what + " must be one line");
      s.clear();
    }
    return s;
  }

  bool Bool(const YAML::Node& node, const std::string& what) {
    bool value = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
      Error(node, what + " must be true or false");
    }
    return value;
  }

  std::string Choice(const YAML::Node& node, const std::string& what, const std::vector<std::string>& choices) {
    const std::string s = Line(node, what);
    if (std::find(choices.begin(), choices.end(), s) != choices.end()) return s;
    std::string message = what + " must be one of";
    for (size_t i = 0; i < choices.size(); ++i) message += (i ? ", '" : " '") + choices[i] + "'";
    message += ", found '" + s + "'" + DidYouMean(s, choices);
    Error(node, message);
    return choices.front();
  }

  std::vector<std::string> Strings(const YAML::Node& node, const std::string& what) {
    std::vector<std::string> out;
    if (!node.IsSequence()) {
      Error(node, what + " must be a list, found " + KindName(node));
      return out;
    }
    for (const auto& item : node) out.push_back(Line(item, "each entry of " + what));
    return out;
  }

  /// A name that becomes a C++ identifier in generated code.
  bool Identifier(const YAML::Node& at, const std::string& name, const std::string& what) {
    const std::string problem = CppIdentifierProblem(name);
    if (problem.empty()) return true;
    Error(at, what + " " + problem);
    return false;
  }

  /// A path relative to the framework folder or the output folder.
  bool RelativePath(const YAML::Node& at, const std::string& path, const std::string& what) {
    bool ok = !path.empty() && path.front() != '/' && path.find('\\') == std::string::npos;
    size_t start = 0;
    while (ok && start <= path.size()) {
      const size_t slash = std::min(path.find('/', start), path.size());
      const std::string part = path.substr(start, slash - start);
      if (part.empty() || part == "." || part == "..") ok = false;
      start = slash + 1;
    }
    if (!ok) Error(at, what + " '" + path + "' must be a relative path inside the folder (no '..', no leading '/')");
    return ok;
  }

  static std::string KindName(const YAML::Node& node) {
    switch (node.Type()) {
      case YAML::NodeType::Null: return "nothing";
      case YAML::NodeType::Scalar: return "a scalar";
      case YAML::NodeType::Sequence: return "a list";
      case YAML::NodeType::Map: return "a mapping";
      case YAML::NodeType::Undefined: return "nothing";
    }
    return "nothing";
  }

 private:
  std::string file_;
  DiagnosticSink& sink_;
};

/// Type references checked once all types are known: (node, type name, what).
struct TypeUse {
  YAML::Node node;
  std::string type;
  std::string what;
  bool allow_void = false;
};

void CheckGlueTemplate(Reader& r, const YAML::Node& node, const std::string& text) {
  const std::vector<std::string>& allowed = GluePlaceholders();
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '$') continue;
    if (i + 1 < text.size() && text[i + 1] == '$') {
      ++i;
      continue;
    }
    const size_t close = text.find('$', i + 1);
    const std::string word = close == std::string::npos ? "" : text.substr(i + 1, close - i - 1);
    if (close == std::string::npos || !IsCppIdentifierSyntax(word)) {
      r.Error(node, "glue template has an unmatched '$' (write '$$' for a literal '$')");
      return;
    }
    if (std::find(allowed.begin(), allowed.end(), word) == allowed.end()) {
      std::string message = "unknown glue placeholder '$" + word + "$'";
      const std::string hint = ClosestName(word, allowed);
      if (!hint.empty()) message += "; did you mean '$" + hint + "$'?";
      r.Error(node, message);
    }
    i = close;
  }
}

void ReadInstances(Reader& r, const YAML::Node& node, Profile& p, std::vector<TypeUse>& uses) {
  r.NamedMap(node, "'instances'", [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
    ProfileInstance inst;
    inst.name = name;
    inst.origin = r.Range(key);
    r.Identifier(key, name, "instance name");
    bool has_type = false;
    r.Map(v, "instance '" + name + "'", {"type", "storage", "access", "init", "doc"},
          [&](const YAML::Node& k, const YAML::Node& x) {
            const std::string& field = k.Scalar();
            if (field == "type") {
              inst.type = r.Line(x, "'type'");
              has_type = true;
              uses.push_back({x, inst.type, "instance '" + name + "'"});
            } else if (field == "storage") {
              inst.by_reference = r.Choice(x, "'storage'", {"value", "reference"}) == "reference";
            } else if (field == "access") {
              inst.writable = r.Choice(x, "'access'", {"read", "write"}) == "write";
            } else if (field == "init") {
              inst.init = r.Line(x, "'init'");
            } else {
              inst.doc = r.String(x, "'doc'");
            }
          });
    if (v.IsMap() && !has_type) r.Error(key, "instance '" + name + "' has no 'type'");
    if (inst.by_reference && !inst.init.empty()) r.Error(key, "reference instance '" + name + "' cannot have an 'init'");
    p.instances.push_back(std::move(inst));
  });
}

/// `RET (T1, T2) const`: the return type (or void), the parameter types, then an optional const.
bool SplitSignature(const std::string& text, ProfileMethod& m, std::string& problem) {
  const size_t open = text.find('(');
  const size_t close = text.rfind(')');
  auto trim = [](const std::string& s) {
    const size_t b = s.find_first_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, s.find_last_not_of(" \t") - b + 1);
  };
  if (open == std::string::npos || close == std::string::npos || close < open) {
    problem = "must look like 'bool (int, Location) const': a return type, the parameter types in parentheses, "
              "then optionally 'const'";
    return false;
  }
  m.return_type = trim(text.substr(0, open));
  const std::string tail = trim(text.substr(close + 1));
  if (!tail.empty() && tail != "const") {
    problem = "may end only with 'const', found '" + tail + "'";
    return false;
  }
  m.is_const = tail == "const";
  if (!IsCppIdentifierSyntax(m.return_type)) {
    problem = "needs a return type name (or void) before '(', found '" + m.return_type + "'";
    return false;
  }
  const std::string params = trim(text.substr(open + 1, close - open - 1));
  m.parameter_types.clear();
  if (params.empty() || params == "void") return true;
  size_t start = 0;
  while (start <= params.size()) {
    const size_t comma = std::min(params.find(',', start), params.size());
    const std::string type = trim(params.substr(start, comma - start));
    if (!IsCppIdentifierSyntax(type)) {
      problem = "parameter " + std::to_string(m.parameter_types.size() + 1) + " must be a type name, found '" + type + "'";
      return false;
    }
    m.parameter_types.push_back(type);
    start = comma + 1;
  }
  if (m.parameter_types.size() > 10) {
    problem = "has more than 10 parameters";
    return false;
  }
  return true;
}

/// A C++ name that may be namespace-qualified: `hunter::HunterKnowledge`, `::Location`.
bool IsQualifiedCppName(const std::string& s) {
  size_t start = s.rfind("::", 0) == 0 ? 2 : 0;
  while (true) {
    const size_t next = s.find("::", start);
    if (!IsCppIdentifierSyntax(s.substr(start, next == std::string::npos ? std::string::npos : next - start))) return false;
    if (next == std::string::npos) return true;
    start = next + 2;
  }
}

/// The `types:` section of a profile, or of a model (`model`: a qualified `cpp` name and a `header`).
void ReadTypes(Reader& r, const YAML::Node& node, std::vector<ProfileType>& types, std::vector<TypeUse>& uses,
               bool model) {
  r.NamedMap(node, "'types'", [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
    ProfileType type;
    type.name = name;
    type.cpp = name;
    type.origin = r.Range(key);
    r.Identifier(key, name, "type name");
    if (std::find(kBuiltinTypes.begin(), kBuiltinTypes.end(), name) != kBuiltinTypes.end()) {
      r.Error(key, "type '" + name + "' is built in and cannot be redefined");
    }
    std::vector<std::string> fields = {"cpp", "members", "methods", "doc"};
    if (model) fields.insert(fields.begin() + 1, "header");
    if (!v.IsNull()) {
      r.Map(v, "type '" + name + "'", fields, [&](const YAML::Node& k, const YAML::Node& x) {
        const std::string& field = k.Scalar();
        if (field == "cpp") {
          type.cpp = r.Line(x, "'cpp'");
          if (model && !IsQualifiedCppName(type.cpp)) {
            r.Error(x, "'cpp' of type '" + name + "' must be a C++ name like 'ns::Type', found '" + type.cpp + "'");
          }
        } else if (field == "header") {
          type.header = r.Line(x, "'header'");
          if (r.RelativePath(x, type.header, "header") &&
              type.header.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./+") !=
                  std::string::npos) {
            r.Error(x, "header '" + type.header + "' may use only letters, digits and '_-./+'");
          }
        } else if (field == "doc") {
          type.doc = r.String(x, "'doc'");
        } else if (field == "members") {
          r.NamedMap(x, "'members' of type '" + name + "'",
                     [&](const std::string& member, const YAML::Node& mk, const YAML::Node& mv) {
                       r.Identifier(mk, member, "member name");
                       const std::string mt = r.Line(mv, "member type");
                       uses.push_back({mv, mt, "member '" + name + "." + member + "'"});
                       type.members.emplace_back(member, mt);
                     });
        } else {
          r.NamedMap(x, "'methods' of type '" + name + "'",
                     [&](const std::string& method, const YAML::Node& mk, const YAML::Node& mv) {
                       ProfileMethod m;
                       m.name = method;
                       m.origin = r.Range(mk);
                       r.Identifier(mk, method, "method name");
                       const std::string text = r.Line(mv, "the signature of method '" + name + "." + method + "'");
                       std::string problem;
                       if (text.empty()) return;
                       if (!SplitSignature(text, m, problem)) {
                         r.Error(mv, "the signature of method '" + name + "." + method + "' " + problem);
                         return;
                       }
                       uses.push_back({mv, m.return_type, "the result of method '" + name + "." + method + "'", true});
                       for (const std::string& t : m.parameter_types) {
                         uses.push_back({mv, t, "a parameter of method '" + name + "." + method + "'"});
                       }
                       type.methods.push_back(std::move(m));
                     });
        }
      });
    }
    for (const ProfileMethod& m : type.methods) {
      for (const auto& member : type.members) {
        if (member.first == m.name) r.Error(key, "type '" + name + "' has a member and a method called '" + m.name + "'");
      }
    }
    types.push_back(std::move(type));
  });
}

void ReadConstants(Reader& r, const YAML::Node& node, Profile& p, std::vector<TypeUse>& uses) {
  r.NamedMap(node, "'constants'", [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
    ProfileConstant c;
    c.name = name;
    c.cpp = name;
    c.origin = r.Range(key);
    r.Identifier(key, name, "constant name");
    bool has_type = false;
    r.Map(v, "constant '" + name + "'", {"type", "cpp"}, [&](const YAML::Node& k, const YAML::Node& x) {
      if (k.Scalar() == "type") {
        c.type = r.Line(x, "'type'");
        has_type = true;
        uses.push_back({x, c.type, "constant '" + name + "'"});
      } else {
        c.cpp = r.Line(x, "'cpp'");
      }
    });
    if (v.IsMap() && !has_type) r.Error(key, "constant '" + name + "' has no 'type'");
    p.constants.push_back(std::move(c));
  });
}

void ReadFunctions(Reader& r, const YAML::Node& node, Profile& p, std::vector<TypeUse>& uses) {
  r.NamedMap(node, "'functions'", [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
    ProfileFunction f;
    f.name = name;
    f.return_type = "void";
    f.origin = r.Range(key);
    r.Identifier(key, name, "function name");
    if (!v.IsNull()) {
      r.Map(v, "function '" + name + "'", {"returns", "params", "cpp", "doc"},
            [&](const YAML::Node& k, const YAML::Node& x) {
              const std::string& field = k.Scalar();
              if (field == "returns") {
                f.return_type = r.Line(x, "'returns'");
                uses.push_back({x, f.return_type, "the result of function '" + name + "'", true});
              } else if (field == "params") {
                if (!x.IsSequence()) {
                  r.Error(x, "'params' must be a list, found " + Reader::KindName(x));
                  return;
                }
                for (const auto& item : x) {
                  f.parameter_types.push_back(r.Line(item, "parameter type"));
                  uses.push_back({item, f.parameter_types.back(), "a parameter of function '" + name + "'"});
                }
              } else if (field == "cpp") {
                f.cpp = r.String(x, "'cpp'");
              } else {
                f.doc = r.String(x, "'doc'");
              }
            });
    }
    if (f.cpp.empty()) {
      f.cpp = name + "(";
      for (size_t i = 0; i < f.parameter_types.size(); ++i) f.cpp += (i ? ", $" : "$") + std::to_string(i);
      f.cpp += ")";
    }
    if (f.parameter_types.size() > 10) r.Error(key, "function '" + name + "' has more than 10 parameters");
    p.functions.push_back(std::move(f));
  });
}

void ReadEvents(Reader& r, const YAML::Node& node, Profile& p, std::vector<TypeUse>& uses) {
  r.NamedMap(node, "'events'", [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
    ProfileEvent e;
    e.name = name;
    e.origin = r.Range(key);
    r.Identifier(key, name, "event name");
    if (!v.IsNull()) {
      r.Map(v, "event '" + name + "'", {"fields", "doc"}, [&](const YAML::Node& k, const YAML::Node& x) {
        if (k.Scalar() == "doc") {
          e.doc = r.String(x, "'doc'");
          return;
        }
        r.NamedMap(x, "'fields' of event '" + name + "'",
                   [&](const std::string& field, const YAML::Node& fk, const YAML::Node& fv) {
                     r.Identifier(fk, field, "field name");
                     e.fields.emplace_back(field, r.Line(fv, "field type"));
                     uses.push_back({fv, e.fields.back().second, "field '" + name + "." + field + "'"});
                   });
      });
    }
    p.events.push_back(std::move(e));
  });
}

void ReadActivities(Reader& r, const YAML::Node& node, Profile& p) {
  r.NamedMap(node, "'activities'", [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
    ProfileActivity a;
    a.name = name;
    a.origin = r.Range(key);
    r.Identifier(key, name, "activity name");
    if (v.IsScalar()) {
      a.cpp = v.Scalar();
    } else {
      r.Map(v, "activity '" + name + "'", {"cpp", "doc"}, [&](const YAML::Node& k, const YAML::Node& x) {
        (k.Scalar() == "cpp" ? a.cpp : a.doc) = r.String(x, "'" + k.Scalar() + "'");
      });
    }
    if (a.cpp.empty()) r.Error(key, "activity '" + name + "' has no 'cpp' statement");
    p.activities.push_back(std::move(a));
  });
}

/// A glue file's template: the text written in the profile, or `{template: FILE}`, the text of
/// FILE beside the profile (so C++ glue is a C++ file there, not a YAML string).
void ReadGlueFile(Reader& r, const std::string& path, const YAML::Node& value, const ProfileFileReader& read_file,
                  Profile& p) {
  if (!value.IsMap()) {
    ProfileGlueFile file{path, r.String(value, "glue template"), r.Range(value)};
    CheckGlueTemplate(r, value, file.text);
    p.glue.files.push_back(std::move(file));
    return;
  }
  bool has_template = false;
  r.Map(value, "glue file '" + path + "'", {"template"}, [&](const YAML::Node&, const YAML::Node& x) {
    has_template = true;
    const std::string name = r.Line(x, "'template'");
    if (!r.RelativePath(x, name, "glue template")) return;
    std::optional<std::string> text = read_file ? read_file(name) : std::nullopt;
    if (!text) {
      r.Error(x, "cannot read glue template '" + name + "' beside the profile");
      return;
    }
    CheckGlueTemplate(r, x, *text);
    p.glue.files.push_back(ProfileGlueFile{path, std::move(*text), r.Range(x)});
  });
  if (!has_template) r.Error(value, "glue file '" + path + "' has no 'template'");
}

void ReadGlue(Reader& r, const YAML::Node& node, const ProfileFileReader& read_file, Profile& p) {
  r.Map(node, "'glue'", {"entry", "files"}, [&](const YAML::Node& k, const YAML::Node& x) {
    if (k.Scalar() == "entry") {
      p.glue.entry = r.Line(x, "'entry'");
      return;
    }
    r.NamedMap(x, "'glue.files'", [&](const std::string& path, const YAML::Node& fk, const YAML::Node& fv) {
      r.RelativePath(fk, path, "glue file");
      ReadGlueFile(r, path, fv, read_file, p);
    });
  });
}

void ReadBuild(Reader& r, const YAML::Node& node, Profile& p) {
  auto paths = [&](const YAML::Node& x, const std::string& what) {
    std::vector<std::string> out = r.Strings(x, what);
    if (x.IsSequence()) {
      size_t i = 0;
      for (const auto& item : x) r.RelativePath(item, out[i++], "path");
    }
    return out;
  };
  r.Map(node, "'build'", {"include_dirs", "sources", "packages", "libraries", "definitions", "host", "module"},
        [&](const YAML::Node& k, const YAML::Node& x) {
          const std::string& field = k.Scalar();
          if (field == "include_dirs") {
            p.build.include_dirs = paths(x, "'include_dirs'");
          } else if (field == "sources") {
            p.build.sources = paths(x, "'sources'");
          } else if (field == "packages") {
            p.build.packages = r.Strings(x, "'packages'");
          } else if (field == "libraries") {
            p.build.libraries = r.Strings(x, "'libraries'");
          } else if (field == "definitions") {
            p.build.definitions = r.Strings(x, "'definitions'");
          } else if (field == "module") {
            ProfileModule module;
            r.Map(x, "'module'", {"sources", "libraries"}, [&](const YAML::Node& mk, const YAML::Node& mx) {
              if (mk.Scalar() == "sources") {
                module.sources = paths(mx, "'sources'");
              } else {
                module.libraries = r.Strings(mx, "'libraries'");
              }
            });
            if (x.IsMap() && module.sources.empty()) r.Error(k, "'module' has no 'sources'");
            p.build.module = std::move(module);
          } else {
            ProfileHost host;
            r.Map(x, "'host'", {"name", "sources"}, [&](const YAML::Node& hk, const YAML::Node& hx) {
              if (hk.Scalar() == "name") {
                host.name = r.Line(hx, "'name'");
                r.Identifier(hx, host.name, "host name");
              } else {
                host.sources = paths(hx, "'sources'");
              }
            });
            if (x.IsMap() && host.name.empty()) r.Error(k, "'host' has no 'name'");
            p.build.host = std::move(host);
          }
        });
}

void ReadNaming(Reader& r, const YAML::Node& node, Profile& p) {
  r.Map(node, "'naming'", {"header_suffix", "source_suffix", "reserved"},
        [&](const YAML::Node& k, const YAML::Node& x) {
          const std::string& field = k.Scalar();
          if (field == "reserved") {
            p.naming.reserved = r.Strings(x, "'reserved'");
            return;
          }
          const std::string suffix = r.Line(x, "'" + field + "'");
          const bool ok = suffix.size() >= 2 && suffix[0] == '.' && IsCppIdentifierSyntax(suffix.substr(1));
          if (!ok) r.Error(x, "'" + field + "' must look like '.h' or '.cc', found '" + suffix + "'");
          (field == "header_suffix" ? p.naming.header_suffix : p.naming.source_suffix) = suffix;
        });
}

void ReadOptions(Reader& r, const YAML::Node& node, Profile& p) {
  r.Map(node, "'options'", {"line_directives"}, [&](const YAML::Node&, const YAML::Node& x) {
    p.line_directives = r.Bool(x, "'line_directives'");
  });
}

void CheckTypeUses(Reader& r, const Profile& p, const std::vector<TypeUse>& uses) {
  std::vector<std::string> known = kBuiltinTypes;
  for (const ProfileType& t : p.types) known.push_back(t.name);
  for (const TypeUse& use : uses) {
    if (use.type.empty() || std::find(known.begin(), known.end(), use.type) != known.end()) continue;
    if (use.allow_void && use.type == "void") continue;
    r.Error(use.node, "unknown type '" + use.type + "' for " + use.what + " (declare it under 'types')" +
                          DidYouMean(use.type, known));
  }
}

}  // namespace

const std::vector<std::string>& GluePlaceholders() {
  static const std::vector<std::string> kNames = {"behavior", "behavior_header", "blackboard", "model", "namespace"};
  return kNames;
}

std::optional<Profile> ParseProfile(const std::string& text, const std::string& display_name,
                                    const std::string& dir, DiagnosticSink& sink, const ProfileFileReader& read_file) {
  const ProfileFileReader from_dir = [&dir](const std::string& relative) -> std::optional<std::string> {
    if (dir.empty()) return std::nullopt;
    std::ifstream in(fs::path(dir) / relative, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
  };
  const int errors_before = sink.error_count();
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    SourceRange at{display_name, {e.mark.line + 1, e.mark.column + 1}, {e.mark.line + 1, e.mark.column + 1}};
    // yaml-cpp's DeepRecursion says only "bad file".
    const bool deep = dynamic_cast<const YAML::DeepRecursion*>(&e) != nullptr;
    sink.Error(at, "invalid YAML: " + (deep ? std::string("nested too deeply (yaml-cpp allows 2000 levels)") : e.msg));
    return std::nullopt;
  }
  Reader r(display_name, sink);
  Profile p;
  p.file = display_name;
  p.dir = dir;
  if (!root.IsMap()) {
    sink.Error(SourceRange{display_name, {1, 1}, {1, 1}}, "a profile must be a YAML mapping with 'name' and 'description'");
    return std::nullopt;
  }
  std::vector<TypeUse> uses;
  bool has_name = false;
  bool has_description = false;
  const std::vector<std::string> keys = {"name",   "description", "includes", "instances", "types",  "constants",
                                         "functions", "events",  "activities", "glue",   "build",  "naming",
                                         "options"};
  try {
    r.Map(root, "the profile", keys, [&](const YAML::Node& k, const YAML::Node& x) {
      const std::string& key = k.Scalar();
      if (key == "name") {
        p.name = r.Line(x, "'name'");
        has_name = true;
        r.Identifier(x, p.name, "profile name");
        const std::string folder = dir.empty() ? "" : fs::path(dir).filename().string();
        if (!folder.empty() && folder != p.name) {
          r.Error(x, "profile name '" + p.name + "' differs from its folder name '" + folder + "'");
        }
      } else if (key == "description") {
        p.description = r.Line(x, "'description'");
        has_description = true;
      } else if (key == "includes") {
        p.includes = r.Strings(x, "'includes'");
        for (const std::string& inc : p.includes) {
          if (inc.empty() || inc.find_first_of("\"\n") != std::string::npos ||
              (inc.front() == '<') != (inc.back() == '>')) {
            r.Error(x, "include '" + inc + "' must be a header name like \"Percept.h\" or \"<vector>\"");
          }
        }
      } else if (key == "instances") {
        ReadInstances(r, x, p, uses);
      } else if (key == "types") {
        ReadTypes(r, x, p.types, uses, false);
      } else if (key == "constants") {
        ReadConstants(r, x, p, uses);
      } else if (key == "functions") {
        ReadFunctions(r, x, p, uses);
      } else if (key == "events") {
        ReadEvents(r, x, p, uses);
      } else if (key == "activities") {
        ReadActivities(r, x, p);
      } else if (key == "glue") {
        ReadGlue(r, x, read_file ? read_file : from_dir, p);
      } else if (key == "build") {
        ReadBuild(r, x, p);
      } else if (key == "naming") {
        ReadNaming(r, x, p);
      } else {
        ReadOptions(r, x, p);
      }
    });
  } catch (const YAML::Exception& e) {
    sink.Error(SourceRange{display_name, {e.mark.line + 1, e.mark.column + 1}, {}}, "invalid profile: " + e.msg);
  }
  if (!has_name) sink.Error(SourceRange{display_name, {1, 1}, {1, 1}}, "the profile has no 'name'");
  if (!has_description) sink.Error(SourceRange{display_name, {1, 1}, {1, 1}}, "the profile has no 'description'");
  CheckTypeUses(r, p, uses);
  // Names share one scope in expressions: an instance, a constant and a function may not collide.
  std::map<std::string, std::string> scope;
  auto claim = [&](const std::string& name, const SourceRange& at, const std::string& what) {
    auto [it, fresh] = scope.emplace(name, what);
    if (!fresh) sink.Error(at, what + " '" + name + "' has the same name as " + it->second + " '" + name + "'");
  };
  for (const ProfileInstance& i : p.instances) claim(i.name, i.origin, "instance");
  for (const ProfileConstant& c : p.constants) claim(c.name, c.origin, "constant");
  for (const ProfileFunction& f : p.functions) claim(f.name, f.origin, "function");
  if (sink.error_count() > errors_before) return std::nullopt;
  return p;
}

std::vector<ProfileType> ReadModelTypes(const YAML::Node& node, const std::string& file, DiagnosticSink& sink) {
  Reader r(file, sink);
  std::vector<ProfileType> types;
  std::vector<TypeUse> uses;  // check-types checks them: it knows the profile's types too
  ReadTypes(r, node, types, uses, true);
  return types;
}

std::optional<Profile> LoadProfileFile(const std::string& path, const std::string& display_name,
                                       DiagnosticSink& sink) {
  std::optional<std::string> text = ReadTextFile(path, display_name, sink);
  if (!text) return std::nullopt;
  return ParseProfile(*text, display_name, fs::path(path).parent_path().string(), sink);
}

std::string FindProfileFile(const std::string& name, const ProfileSearchPath& path) {
  if (!IsCppIdentifierSyntax(name)) return "";
  for (const std::string& dir : path.dirs) {
    const fs::path file = fs::path(dir) / name / "profile.yaml";
    std::error_code ec;
    if (fs::is_regular_file(file, ec)) return file.string();
  }
  return "";
}

std::vector<std::pair<std::string, std::string>> ListProfileFiles(const ProfileSearchPath& path) {
  std::map<std::string, std::string> found;
  for (const std::string& dir : path.dirs) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const fs::path file = it->path() / "profile.yaml";
      const std::string name = it->path().filename().string();
      std::error_code ec2;
      if (IsCppIdentifierSyntax(name) && fs::is_regular_file(file, ec2)) found.emplace(name, file.string());
    }
  }
  return {found.begin(), found.end()};
}

}  // namespace kse
