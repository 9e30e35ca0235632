// The fuzzing dictionary fuzz/config.dict holds every key and string value of the configuration
// (regenerate it with fuzz/make_dictionary.py when this fails).

#include <gtest/gtest.h>

#include <cstdio>

#include <nlohmann/json.hpp>

#include "tests/apps/run_dctsync.hpp"

namespace dctsync::testing {
namespace {

// Adds every key of `j` and every string value, as the dictionary writes them ("\"key\"").
void Collect(const nlohmann::json& j, std::vector<std::string>& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      out.push_back(key);
      Collect(value, out);
    }
  } else if (j.is_array()) {
    for (const auto& value : j) Collect(value, out);
  } else if (j.is_string() && !j.get<std::string>().empty()) {
    out.push_back(j.get<std::string>());
  }
}

// Returns the JSON string literal of `word` as a libFuzzer dictionary entry: printable ASCII as
// is, backslash and quote escaped, every other byte \xNN (libFuzzer's dictionary syntax).
std::string DictionaryEntry(const std::string& word) {
  std::string entry = "\"";
  for (const unsigned char c : nlohmann::json(word).dump()) {
    char hex[5];
    std::snprintf(hex, sizeof hex, "\\x%02X", c);
    if (c == '\\' || c == '"')
      entry += std::string{'\\', static_cast<char>(c)};
    else
      entry += c >= 0x20 && c < 0x7F ? std::string(1, static_cast<char>(c)) : std::string(hex);
  }
  return entry + "\"";
}

TEST(FuzzDictionary, HoldsEveryConfigKeyAndStringValue) {
  const auto run = RunDctsync({"config", "--dump"});
  ASSERT_EQ(run.status, 0) << run.err;
  std::vector<std::string> words;
  Collect(nlohmann::json::parse(run.out), words);
  ASSERT_GT(words.size(), 100u);
  const std::string dictionary = ReadText(DCTSYNC_SOURCE_DIR "/fuzz/config.dict");
  for (const auto& word : words) {
    const std::string entry = DictionaryEntry(word);
    EXPECT_NE(dictionary.find("\n" + entry + "\n"), std::string::npos) << "fuzz/config.dict lacks " << entry;
  }
}

}  // namespace
}  // namespace dctsync::testing
