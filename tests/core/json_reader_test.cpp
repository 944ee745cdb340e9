#include "core/json_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "core/error.h"
#include "core/json_writer.h"
#include "tests/test_support.h"

namespace ivrl {
namespace {

TEST(JsonReader, ReadsBackTheNumbersJsonObjectWrote) {
  testing::ScratchDir dir;
  const std::string path = dir.file("eval.json");
  JsonObject()
      .add("algo", "iv-ppo")
      .add("steps", 1000000.0)
      .add("score_mean", -12.625)
      .add("score_std", std::nan(""))
      .add("tiny", 1.5e-300)
      .write(path);
  const std::map<std::string, double> numbers = read_json_numbers(path);
  ASSERT_EQ(numbers.size(), 3u);  // the string and the null (NaN written) are left out
  EXPECT_EQ(numbers.at("steps"), 1000000.0);
  EXPECT_EQ(numbers.at("score_mean"), -12.625);
  EXPECT_EQ(numbers.at("tiny"), 1.5e-300);
}

TEST(JsonReader, AQuotedNumberIsAStringAndNestedValuesAreLeftOut) {
  testing::ScratchDir dir;
  const std::string path = dir.file("x.json");
  testing::write_text(path, "{\"a\": \"7\", \"b\": [1, 2], \"c\": {\"d\": 1}, \"e\": true, \"f\": 3}");
  const std::map<std::string, double> numbers = read_json_numbers(path);
  ASSERT_EQ(numbers.size(), 1u);
  EXPECT_EQ(numbers.at("f"), 3.0);
}

// YAML's .inf and .nan are no JSON numbers: `"steps": .inf` made ivrl-sweep count a run done at any total.
TEST(JsonReader, YamlsInfinityAndNanAreNotNumbers) {
  testing::ScratchDir dir;
  const std::string path = dir.file("eval.json");
  testing::write_text(path, "{\"steps\": .inf, \"a\": -.Inf, \"b\": .nan, \"c\": 1e999, \"f\": 3}");
  std::set<std::string> others;
  const std::map<std::string, double> numbers = read_json_numbers(path, &others);
  ASSERT_EQ(numbers.size(), 1u);
  EXPECT_EQ(numbers.at("f"), 3.0);
  EXPECT_EQ(others, (std::set<std::string>{"a", "b", "c", "steps"}));
}

TEST(JsonReader, DamagedMissingAndOversizedFilesAreRefusedNamingTheFile) {
  testing::ScratchDir dir;
  const std::string list = dir.file("list.json");
  testing::write_text(list, "[1, 2]");
  try {
    read_json_numbers(list);
    ADD_FAILURE() << "accepted a list";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(list + ": not a JSON object"), std::string::npos) << e.what();
  }
  const std::string cut = dir.file("cut.json");
  testing::write_text(cut, "{\"steps\": 10, \"score");
  EXPECT_THROW(read_json_numbers(cut), ConfigError);
  EXPECT_THROW(read_json_numbers(dir.file("missing.json")), IoError);
  const std::string big = dir.file("big.json");
  testing::write_text(big, "{\"a\": \"" + std::string(kMaxJsonFileBytes, 'x') + "\"}");
  EXPECT_THROW(read_json_numbers(big), IoError);
}

}  // namespace
}  // namespace ivrl
