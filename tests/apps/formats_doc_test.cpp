// docs/formats.md names every key that the commands write to metrics.json, tune.json, design.json and
// summary.json: the files are made by the built executable on small, fast configurations and walked
// key by key, array elements included.

#include <cctype>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/apps/run_dctsync.hpp"

namespace dctsync::testing {
namespace {

using Json = nlohmann::ordered_json;

// Returns docs/formats.md.
std::string FormatsDoc() { return ReadText(DCTSYNC_SOURCE_DIR "/docs/formats.md"); }

// Every identifier written between backticks in the section "## <file>" of docs/formats.md
// (`a.b[i].c` names a, b, i and c); empty when there is no such section.
std::set<std::string> DocumentedNames(const std::string& file) {
  const std::string doc = FormatsDoc();
  const std::size_t start = doc.find("\n## " + file + "\n");
  if (start == std::string::npos) return {};
  const std::string text = doc.substr(start, doc.find("\n## ", start + 1) - start);
  std::set<std::string> names;
  bool in_code = false;
  std::string word;
  for (const char c : text) {
    const bool identifier = std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    if (in_code && identifier) {
      word += c;
      continue;
    }
    if (!word.empty()) names.insert(word), word.clear();
    if (c == '`') in_code = !in_code;
  }
  return names;
}

// How the walk treats the members of an object.
enum class Members {
  kUserNamed,  // keys chosen by the user or the data (controller names, config paths, result columns):
               // the doc names their pattern, e.g. `<controller name>`; only their values are walked
  kConfig,     // the resolved configuration: its fields are those of `dctsync config --dump`
};

// The objects whose members are not fixed names, by the end of their key path (arrays dropped, a
// user-named key written as *), and the pattern the doc uses for their keys.
struct ObjectRule {
  std::string path_end;
  Members kind;
  std::string pattern;
};

const std::vector<ObjectRule>& ObjectRules() {
  static const std::vector<ObjectRule> rules = {
      {"config", Members::kConfig, "config"},
      {"tuned_config", Members::kConfig, "tuned_config"},
      {"loops", Members::kUserNamed, "<controller name>"},
      {"metrics", Members::kUserNamed, "<column>"},
      {"probabilities", Members::kUserNamed, "<column>_probability"},
      {"parameters", Members::kUserNamed, "<config path>"},
      {"draw", Members::kUserNamed, "<config path>"},
      {"draws", Members::kUserNamed, "<case name>"},
      {"draws.*", Members::kUserNamed, "<config path>"},
  };
  return rules;
}

const ObjectRule* RuleFor(const std::string& path) {
  for (const auto& rule : ObjectRules()) {
    const std::string& end = rule.path_end;
    if (path == end || (path.size() > end.size() && path.compare(path.size() - end.size(), end.size(), end) == 0 &&
                        path[path.size() - end.size() - 1] == '.'))
      return &rule;
  }
  return nullptr;
}

// Collects the path of every key below `j` that `documented` does not name; `pattern` is the key
// path of `j` with arrays dropped and user-named keys as *, `shown` the same with indices and names.
void Walk(const Json& j, const std::string& pattern, const std::string& shown, const std::set<std::string>& documented,
          std::vector<std::string>& missing) {
  if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      Walk(j[i], pattern, shown + "[" + std::to_string(i) + "]", documented, missing);
    return;
  }
  if (!j.is_object()) return;
  const ObjectRule* rule = RuleFor(pattern);
  if (rule && rule->kind == Members::kConfig) return;
  const bool user_named = rule && rule->kind == Members::kUserNamed;
  for (const auto& [key, value] : j.items()) {
    if (!user_named && !documented.count(key)) missing.push_back(shown.empty() ? key : shown + "." + key);
    const std::string next = user_named ? "*" : key;
    Walk(value, pattern.empty() ? next : pattern + "." + next, shown.empty() ? key : shown + "." + key, documented,
         missing);
  }
}

// The keys of the JSON file at `path` that the section of docs/formats.md on `file` does not name.
std::vector<std::string> UndocumentedKeys(const std::string& path, const std::string& file) {
  std::vector<std::string> missing;
  Walk(Json::parse(ReadText(path)), "", "", DocumentedNames(file), missing);
  return missing;
}

std::string Lines(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += "\n  " + i;
  return out;
}

// Runs `dctsync <arguments>` and expects it to finish (status 0, or 1: a result to see as a failure).
void ExpectFinishes(const std::vector<std::string>& arguments) {
  const RunResult r = RunDctsync(arguments);
  EXPECT_LE(r.status, 1) << arguments.front() << ": " << r.err;
}

TEST(FormatsDoc, NamesEveryKeyOfMetricsJson) {
  const std::string dir = MakeTempFolder("formats_metrics");
  ExpectFinishes({"simulate", "--out", dir + "/closed"});
  WriteText(dir + "/open_loop.json",
            R"({"scenario": {"pressure_profile": {"t_s": [0, 0.05, 0.3], "p1_req_Pa": [0, 6e5, 0],
                             "p2_req_Pa": [2e5, 2e5, 2e5]}, "duration_s": 0.4}})");
  ExpectFinishes({"simulate", "--open-loop", "--config", dir + "/open_loop.json", "--out", dir + "/open"});
  const auto closed = UndocumentedKeys(dir + "/closed/metrics.json", "metrics.json");
  const auto open = UndocumentedKeys(dir + "/open/metrics.json", "metrics.json");
  EXPECT_TRUE(closed.empty()) << "metrics.json keys not in docs/formats.md:" << Lines(closed);
  EXPECT_TRUE(open.empty()) << "open-loop metrics.json keys not in docs/formats.md:" << Lines(open);
  std::filesystem::remove_all(dir);
}

TEST(FormatsDoc, NamesEveryKeyOfDesignJson) {
  const std::string dir = MakeTempFolder("formats_design");
  ExpectFinishes({"design", "--out", dir + "/transport"});
  // A user plant with an integrator and no dead time: the rules that need L say why they do not apply.
  ExpectFinishes({"design", "--set", R"(design.plant={"num": [2], "den": [1, 3, 0], "input_delay_s": 0})",
                  "--set", "design.domain=\"discrete\"", "--set", "design.sample_time_s=0.1", "--set",
                  R"(design.controllers=[{"name": "P", "type": "gain", "K": 1.0},
                                         {"name": "PID", "type": "pid", "K": 1.0, "Ki_per_s": 0.5, "Kd_s": 0.1}])",
                  "--out", dir + "/user"});
  const auto transport = UndocumentedKeys(dir + "/transport/design.json", "design.json");
  const auto user = UndocumentedKeys(dir + "/user/design.json", "design.json");
  EXPECT_TRUE(transport.empty()) << "design.json keys not in docs/formats.md:" << Lines(transport);
  EXPECT_TRUE(user.empty()) << "design.json keys (user plant) not in docs/formats.md:" << Lines(user);
  std::filesystem::remove_all(dir);
}

TEST(FormatsDoc, NamesEveryKeyOfTuneJson) {
  const std::string dir = MakeTempFolder("formats_tune");
  ExpectFinishes({"tune", "--max-evals", "8", "--pareto", "2", "--set", "tune.scenarios=[\"normal\"]", "--set",
                  "tune.monte_carlo_draws=1", "--set", "tune.line_scan_points=2", "--set", "tune.validation_draws=2",
                  "--set", "tune.selection_draws=2", "--set", "tune.screening_draws=2", "--out", dir});
  const auto missing = UndocumentedKeys(dir + "/tune.json", "tune.json");
  EXPECT_TRUE(missing.empty()) << "tune.json keys not in docs/formats.md:" << Lines(missing);
  std::filesystem::remove_all(dir);
}

TEST(FormatsDoc, NamesEveryKeyOfSummaryJson) {
  const std::string dir = MakeTempFolder("formats_sweep");
  WriteText(dir + "/sweep.json",
            R"({"sweep": {"mode": "grid", "analysis": "both", "scenarios": ["normal"],
                          "axes": [{"path": "plant.hydraulics.delay_s", "values": [0.006, 0.007]}]}})");
  ExpectFinishes({"sweep", "--config", dir + "/sweep.json", "--jobs", "2", "--out", dir + "/out"});
  const auto missing = UndocumentedKeys(dir + "/out/summary.json", "summary.json");
  EXPECT_TRUE(missing.empty()) << "summary.json keys not in docs/formats.md:" << Lines(missing);
  std::filesystem::remove_all(dir);
}

// The walk itself: an undocumented key is found at any depth, inside arrays, and below a
// user-named object, whose own keys are not checked.
TEST(FormatsDoc, TheWalkFindsAnUndocumentedKeyAtAnyDepth) {
  const Json j = Json::parse(R"({"a": [{"b": 1, "zz_undocumented": 2}], "loops": {"My loop": {"c": 3}}})");
  std::vector<std::string> missing;
  Walk(j, "", "", {"a", "b", "c", "loops"}, missing);
  EXPECT_EQ(missing, (std::vector<std::string>{"a[0].zz_undocumented"}));
  missing.clear();
  Walk(j, "", "", {"a", "b", "loops"}, missing);
  EXPECT_EQ(missing, (std::vector<std::string>{"a[0].zz_undocumented", "loops.My loop.c"}));
}

// Every pattern the walk accepts instead of key names is itself documented, and each file has its section.
TEST(FormatsDoc, DocumentsThePatternOfEveryUserNamedObject) {
  const std::string text = FormatsDoc();
  for (const auto& rule : ObjectRules())
    EXPECT_NE(text.find("`" + rule.pattern + "`"), std::string::npos) << rule.pattern;
  for (const char* file : {"metrics.json", "design.json", "tune.json", "summary.json"})
    EXPECT_FALSE(DocumentedNames(file).empty()) << "no section ## " << file;
}

}  // namespace
}  // namespace dctsync::testing
