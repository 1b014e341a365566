// The JSON Schemas of schemas/ against the readers they describe, so they cannot drift apart:
// every fixed-key mapping has the same keys in the schema and in the reader, every bundled file
// validates, and files the readers reject are rejected by the schema too.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <functional>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "json.h"
#include "model/source_files.h"
#include "parse/annotations_loader.h"
#include "parse/profile_loader.h"
#include "schema_check.h"

namespace kse::testing {
namespace {

namespace fs = std::filesystem;
using KeySets = std::map<std::string, std::set<std::string>>;

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Json LoadSchema(const std::string& name) {
  Json schema;
  std::string error;
  EXPECT_TRUE(ParseJson(Read(fs::path(KSE_SOURCE_DIR) / "schemas" / name), schema, error)) << name << ": " << error;
  return schema;
}

/// Every object schema that lists `properties`, by path: "" is the top, "a/*" the values of the
/// mapping `a`, "a/b" the member b of a (alternatives of anyOf share their parent's path).
void CollectKeys(const Json& root, const Json& schema, const std::string& path, KeySets& out) {
  if (const Json* ref = schema.Find("$ref")) {
    const Json* target = root.Find("definitions")->Find(ref->string.substr(std::string("#/definitions/").size()));
    if (target != nullptr) CollectKeys(root, *target, path, out);
  }
  auto join = [&](const std::string& part) { return path.empty() ? part : path + "/" + part; };
  if (const Json* properties = schema.Find("properties")) {
    for (const auto& [key, member] : properties->members) {
      out[path].insert(key);
      CollectKeys(root, member, join(key), out);
    }
  }
  if (const Json* more = schema.Find("additionalProperties"); more != nullptr && more->type == Json::Type::kObject) {
    CollectKeys(root, *more, join("*"), out);
  }
  for (const char* alternatives : {"anyOf", "oneOf"}) {
    if (const Json* list = schema.Find(alternatives)) {
      for (const Json& option : list->items) CollectKeys(root, option, path, out);
    }
  }
}

KeySets SchemaKeys(const Json& schema) {
  KeySets keys;
  CollectKeys(schema, schema, "", keys);
  return keys;
}

std::string Diagnostics(const DiagnosticSink& sink) { return RenderDiagnostics(sink, SourceFiles()); }

std::string LoadAnnotationsText(const std::string& text) {
  DiagnosticSink sink;
  LoadAnnotations(text, "m.kse.yaml", sink);
  return Diagnostics(sink);
}

std::string LoadProfileText(const std::string& text) {
  DiagnosticSink sink;
  ParseProfile(text, "profile.yaml", "", sink);
  return Diagnostics(sink);
}

/// A minimal file reaching each fixed-key mapping, with PROBE where the key under test goes.
const std::map<std::string, std::string> kAnnotationProbes = {
    {"", "PROBE: 1\n"},
    {"types/*", "types: {T: {PROBE: 1}}\n"},
    {"variables/*", "variables: {v: {type: int, PROBE: 1}}\n"},
    {"events/*", "events: {e: {PROBE: 1}}\n"},
    {"activities/*", "activities: {a: {call: f, PROBE: 1}}\n"},
};

const std::map<std::string, std::string> kProfileProbes = {
    {"", "name: p\ndescription: d\nPROBE: 1\n"},
    {"instances/*", "name: p\ndescription: d\ninstances: {i: {type: int, PROBE: 1}}\n"},
    {"types/*", "name: p\ndescription: d\ntypes: {T: {PROBE: 1}}\n"},
    {"constants/*", "name: p\ndescription: d\nconstants: {c: {type: int, PROBE: 1}}\n"},
    {"functions/*", "name: p\ndescription: d\nfunctions: {f: {PROBE: 1}}\n"},
    {"events/*", "name: p\ndescription: d\nevents: {e: {PROBE: 1}}\n"},
    {"activities/*", "name: p\ndescription: d\nactivities: {a: {cpp: x, PROBE: 1}}\n"},
    {"glue", "name: p\ndescription: d\nglue: {PROBE: 1}\n"},
    {"glue/files/*", "name: p\ndescription: d\nglue: {files: {a.cc: {template: a.cc.in, PROBE: 1}}}\n"},
    {"build", "name: p\ndescription: d\nbuild: {PROBE: 1}\n"},
    {"build/host", "name: p\ndescription: d\nbuild: {host: {name: h, PROBE: 1}}\n"},
    {"build/module", "name: p\ndescription: d\nbuild: {module: {sources: [a.cc], PROBE: 1}}\n"},
    {"naming", "name: p\ndescription: d\nnaming: {PROBE: 1}\n"},
    {"options", "name: p\ndescription: d\noptions: {PROBE: 1}\n"},
};

std::string Probe(std::string probe, const std::string& key) {
  return probe.replace(probe.find("PROBE"), 5, key);
}

std::set<std::string> PathsOf(const std::map<std::string, std::string>& probes) {
  std::set<std::string> paths;
  for (const auto& [path, text] : probes) paths.insert(path);
  return paths;
}

std::set<std::string> PathsOf(const KeySets& keys) {
  std::set<std::string> paths;
  for (const auto& [path, set] : keys) paths.insert(path);
  return paths;
}

/// Every key named anywhere: both schemas, the bundled profiles and models, the docs' YAML examples.
std::set<std::string> CandidateKeys() {
  std::set<std::string> keys;
  for (const char* name : {"kse.schema.json", "profile.schema.json"}) {
    for (const auto& [path, set] : SchemaKeys(LoadSchema(name))) keys.insert(set.begin(), set.end());
  }
  std::function<void(const YAML::Node&)> walk = [&](const YAML::Node& node) {
    if (node.IsMap()) {
      for (const auto& e : node) {
        keys.insert(e.first.Scalar());
        walk(e.second);
      }
    } else if (node.IsSequence()) {
      for (const auto& item : node) walk(item);
    }
  };
  for (const char* dir : {"frameworks", "models"}) {
    for (const auto& e : fs::recursive_directory_iterator(fs::path(KSE_SOURCE_DIR) / dir)) {
      const std::string name = e.path().filename().string();
      if (name == "profile.yaml" || (name.size() > 9 && name.substr(name.size() - 9) == ".kse.yaml")) {
        walk(YAML::LoadFile(e.path().string()));
      }
    }
  }
  for (const char* doc : {"docs/profiles.md", "docs/annotations.md"}) {
    const std::string text = Read(fs::path(KSE_SOURCE_DIR) / doc);
    const std::regex key(R"((^|\n) *([a-z_]+):)");
    for (std::sregex_iterator it(text.begin(), text.end(), key), end; it != end; ++it) keys.insert((*it)[2].str());
  }
  // Keys of fixed-key mappings are identifiers; the others (transition keys, glue file names) are
  // user names, which any named mapping accepts.
  std::set<std::string> identifiers;
  const std::regex identifier("[A-Za-z_][A-Za-z0-9_]*");
  for (const std::string& k : keys) {
    if (std::regex_match(k, identifier)) identifiers.insert(k);
  }
  return identifiers;
}

/// Every schema key at the probe's place is accepted by the reader (no "unknown key"), and every
/// other key named anywhere (CandidateKeys) is rejected as unknown.
void CheckAgainstCandidates(const std::set<std::string>& keys, const std::string& probe,
                            const std::function<std::string(const std::string&)>& load) {
  const std::set<std::string> candidates = CandidateKeys();
  EXPECT_GT(candidates.size(), 40u);
  for (const std::string& key : candidates) {
    const std::string out = load(Probe(probe, key));
    const bool rejected = out.find("unknown key '" + key + "'") != std::string::npos;
    EXPECT_EQ(rejected, keys.count(key) == 0) << "key '" << key << "': " << out;
  }
}

TEST(KseSchema, HasAProbeForEveryMappingWithFixedKeys) {
  EXPECT_EQ(PathsOf(SchemaKeys(LoadSchema("kse.schema.json"))), PathsOf(kAnnotationProbes));
}

TEST(KseSchema, ListsExactlyTheKeysTheReaderAccepts) {
  const KeySets schema = SchemaKeys(LoadSchema("kse.schema.json"));
  for (const auto& [path, probe] : kAnnotationProbes) {
    SCOPED_TRACE(path);
    // Where the reader names what it expected ("unknown key 'zz_unknown' (expected 'a', 'b' and
    // 'c')"), that list is the whole truth; the candidates cover the other mappings.
    const std::string out = LoadAnnotationsText(Probe(probe, "zz_unknown"));
    std::smatch m;
    const std::set<std::string> keys = schema.count(path) ? schema.at(path) : std::set<std::string>{};
    CheckAgainstCandidates(keys, probe, LoadAnnotationsText);
    ASSERT_NE(out.find("unknown key 'zz_unknown'"), std::string::npos) << out;
    if (!std::regex_search(out, m, std::regex(R"(unknown key 'zz_unknown'.*\(expected ([^)]*)\))"))) continue;
    std::set<std::string> reader;
    const std::string list = m[1].str();
    const std::regex quoted("'([^']*)'");
    for (std::sregex_iterator it(list.begin(), list.end(), quoted), end; it != end; ++it) {
      reader.insert((*it)[1].str());
    }
    EXPECT_EQ(keys, reader);
  }
}

TEST(ProfileSchema, HasAProbeForEveryMappingWithFixedKeys) {
  EXPECT_EQ(PathsOf(SchemaKeys(LoadSchema("profile.schema.json"))), PathsOf(kProfileProbes));
}

TEST(ProfileSchema, TheReaderAcceptsEveryKeyOfTheSchemaAndNoOtherKnownKey) {
  const KeySets schema = SchemaKeys(LoadSchema("profile.schema.json"));
  for (const auto& [path, probe] : kProfileProbes) {
    SCOPED_TRACE(path);
    CheckAgainstCandidates(schema.at(path), probe, LoadProfileText);
  }
}

std::vector<fs::path> BundledFiles(bool profiles) {
  std::vector<fs::path> files;
  const fs::path root(KSE_SOURCE_DIR);
  for (const fs::path& dir : {root / "models", root / "frameworks", root / "tests/fmt/odd"}) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      const bool is_profile = name == "profile.yaml";
      const bool is_model = name.size() > 9 && name.substr(name.size() - 9) == ".kse.yaml";
      if (profiles ? is_profile : is_model) files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> Validate(const Json& schema, const std::string& yaml) {
  std::vector<std::string> errors;
  SchemaChecker(schema).Check(schema, FromYaml(YAML::Load(yaml)), "", errors);
  return errors;
}

std::string Lines(const std::vector<std::string>& errors) {
  std::string out;
  for (const std::string& e : errors) out += e + "\n";
  return out;
}

TEST(KseSchema, EveryBundledAnnotationsFileValidates) {
  const Json schema = LoadSchema("kse.schema.json");
  const std::vector<fs::path> files = BundledFiles(false);
  EXPECT_GE(files.size(), 10u);
  for (const fs::path& f : files) EXPECT_EQ(Lines(Validate(schema, Read(f))), "") << f;
}

TEST(ProfileSchema, EveryBundledProfileValidates) {
  const Json schema = LoadSchema("profile.schema.json");
  const std::vector<fs::path> files = BundledFiles(true);
  EXPECT_GE(files.size(), 4u);
  for (const fs::path& f : files) EXPECT_EQ(Lines(Validate(schema, Read(f))), "") << f;
}

TEST(KseSchema, RejectsWhatTheReaderRejects) {
  const Json schema = LoadSchema("kse.schema.json");
  for (const char* bad : {
           "framwork: console\n",                                  // unknown key
           "transitions:\n  \"a -> b\": [x]\n",                    // an unquoted '[' reads as a list
           "transitions:\n  \"a - b\": \"\"\n",                    // no arrow
           "variables:\n  x: {type: int, initial: 0}\n",           // unknown variable key
           "variables:\n  x: {init: 0}\n",                         // no type
           "variables:\n  raise: bool\n",                          // reserved name
           "events: {e: {fields: {1x: int}}}\n",                   // not an identifier
           "activities:\n  a: {call: \"not a name\"}\n",           // call is not a C++ name
           "activities:\n  a: {call: f, header: \"../x.h\"}\n",    // header leaves the folder
           "activities:\n  a: [x]\n",                              // neither name nor mapping
       }) {
    SCOPED_TRACE(bad);
    EXPECT_NE(Lines(Validate(schema, bad)), "");
    EXPECT_NE(LoadAnnotationsText(bad), "") << "the reader accepts it: the negative case is wrong";
  }
}

TEST(ProfileSchema, RejectsWhatTheReaderRejects) {
  const Json schema = LoadSchema("profile.schema.json");
  for (const char* bad : {
           "description: d\n",                                               // no name
           "name: p\ndescription: d\nbuild: {sources: [../x.cc]}\n",          // path leaves the folder
           "name: p\ndescription: d\ninstances: {i: {storage: owned, type: int}}\n",  // bad storage
           "name: p\ndescription: d\nnaming: {header_suffix: h}\n",           // suffix without a dot
           "name: p\ndescription: d\noptions: {line_directives: maybe}\n",    // not a boolean
           "name: p\ndescription: d\nconstants: {c: {cpp: C}}\n",             // no type
       }) {
    SCOPED_TRACE(bad);
    EXPECT_NE(Lines(Validate(schema, bad)), "");
    EXPECT_NE(LoadProfileText(bad), "") << "the reader accepts it: the negative case is wrong";
  }
}

TEST(SchemaCheck, ReportsKeywordsItDoesNotKnow) {
  Json schema;
  std::string error;
  ASSERT_TRUE(ParseJson(R"({"type": "object", "maxProperties": 1})", schema, error)) << error;
  std::vector<std::string> errors;
  SchemaChecker(schema).Check(schema, FromYaml(YAML::Load("a: 1")), "", errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("maxProperties"), std::string::npos);
}

TEST(Json, RejectsWhatIsNotStrictJson) {
  Json v;
  std::string error;
  for (const char* bad : {"{\"a\": 1,}", "{a: 1}", "[1 2]", "{\"a\": 1, \"a\": 2}", "'x'", "01", "{\"a\": tru}", ""}) {
    EXPECT_FALSE(ParseJson(bad, v, error)) << bad;
  }
  ASSERT_TRUE(ParseJson(R"({"s": "\u03c9\n", "n": -1.5e3, "l": [true, null]})", v, error)) << error;
  EXPECT_EQ(v.Find("s")->string, "\xCF\x89\n");
  EXPECT_EQ(v.Find("n")->number, -1500);
}

}  // namespace
}  // namespace kse::testing
