#include "core/json_writer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/test_support.h"

namespace ivrl {
namespace {

TEST(JsonObject, DumpsExactText) {
  JsonObject json;
  json.add("env", "cartpole").add("agent_steps_per_s", 2.5e6).add("episodes", 3).add("bad", NAN);
  EXPECT_EQ(json.dump(),
            "{\n  \"env\": \"cartpole\",\n  \"agent_steps_per_s\": 2500000,\n  \"episodes\": 3,\n  \"bad\": null\n}\n");
}

TEST(JsonObject, QuotesControlCharacters) {
  EXPECT_EQ(json_quote("a\"b\\c\n\x01"), "\"a\\\"b\\\\c\\n\\u0001\"");
}

TEST(JsonObject, WritesTheFile) {
  ivrl::testing::ScratchDir dir;
  JsonObject json;
  json.add("x", 1);
  json.write(dir.file("out.json"));
  EXPECT_EQ(ivrl::testing::slurp(dir.file("out.json")), "{\n  \"x\": 1\n}\n");
}

TEST(JsonObject, EmptyObject) {
  EXPECT_EQ(JsonObject().dump(), "{\n}\n");
}

}  // namespace
}  // namespace ivrl
