#include "core/config.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "core/error.h"

namespace ivrl {
namespace {

struct OptimizerConfig {
  double lr = 1e-4;
  std::string kind = "adam";

  void describe(ConfigSchema& schema) {
    schema.add("lr", &lr, "learning rate").greater_than(0).max(1);
    schema.add("kind", &kind, "optimizer").choices({"adam", "rmsprop"});
  }
};

struct RunConfig {
  int threads = 1;
  std::int64_t steps = 1000;
  std::uint64_t seed = 0;
  float gamma = 0.99F;
  bool verbose = false;
  std::vector<std::string> buttons = {"ATTACK"};
  std::vector<double> weights = {0.25, 0.75};
  OptimizerConfig optimizer;

  void describe(ConfigSchema& schema) {
    schema.add("threads", &threads, "worker threads").min(1);
    schema.add("steps", &steps, "agent steps").min(0);
    schema.add("seed", &seed, "run seed");
    schema.add("gamma", &gamma, "discount").min(0).max(1);
    schema.add("verbose", &verbose, "log more");
    schema.add("buttons", &buttons, "buttons in order").choices({"ATTACK", "TURN_LEFT", "TURN_RIGHT"});
    schema.add("weights", &weights, "fixed utility weights").min(0);
    schema.section("optimizer", &optimizer, "optimizer settings");
  }
};

class ConfigTest : public ::testing::Test {
 protected:
  ConfigTest() { config_.describe(schema_); }

  // Loads `yaml` and returns the ConfigError message (empty if it loaded).
  std::string load_error(const std::string& yaml) {
    try {
      load_yaml_string(yaml, "run.yaml", schema_);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  std::string override_error(const std::string& assignment) {
    try {
      apply_override(schema_, assignment);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }

  RunConfig config_;
  ConfigSchema schema_;
};

TEST_F(ConfigTest, DefaultsLiveInTheStruct) {
  load_yaml_string("", "empty.yaml", schema_);
  EXPECT_EQ(config_.threads, 1);
  EXPECT_DOUBLE_EQ(config_.optimizer.lr, 1e-4);
  EXPECT_EQ(config_.optimizer.kind, "adam");
}

TEST_F(ConfigTest, LoadsEveryTypeAndNestedSections) {
  load_yaml_string(
      "threads: 4\nsteps: 5000000000\nseed: 18446744073709551615\ngamma: 0.5\nverbose: true\n"
      "buttons: [TURN_LEFT, ATTACK]\nweights: [1, 2.5]\noptimizer:\n  lr: 0.001\n  kind: rmsprop\n",
      "run.yaml", schema_);
  EXPECT_EQ(config_.threads, 4);
  EXPECT_EQ(config_.steps, 5000000000LL);
  EXPECT_EQ(config_.seed, 18446744073709551615ULL);
  EXPECT_FLOAT_EQ(config_.gamma, 0.5F);
  EXPECT_TRUE(config_.verbose);
  EXPECT_EQ(config_.buttons, (std::vector<std::string>{"TURN_LEFT", "ATTACK"}));
  EXPECT_EQ(config_.weights, (std::vector<double>{1.0, 2.5}));
  EXPECT_DOUBLE_EQ(config_.optimizer.lr, 0.001);
  EXPECT_EQ(config_.optimizer.kind, "rmsprop");
}

TEST_F(ConfigTest, UnknownKeyNamesFileLineKeyAndSuggestion) {
  EXPECT_EQ(
      load_error("threads: 2\noptimizer:\n  lr: 0.1\n  knd: adam\n"),
      "run.yaml:4: unknown key 'optimizer.knd'; did you mean 'optimizer.kind'?; allowed in 'optimizer': lr, kind");
  EXPECT_EQ(load_error("zzzzzz: 1\n"),
            "run.yaml:1: unknown key 'zzzzzz'; allowed at the top level: threads, steps, seed, gamma, verbose, "
            "buttons, weights, optimizer");
}

TEST_F(ConfigTest, WrongTypeNamesKeyValueAndWhatIsAllowed) {
  EXPECT_EQ(load_error("threads: four\n"), "run.yaml:1: threads = 'four': expected an integer ≥ 1 (worker threads)");
  EXPECT_EQ(load_error("threads: 1.5\n"), "run.yaml:1: threads = '1.5': expected an integer ≥ 1 (worker threads)");
  EXPECT_EQ(load_error("verbose: 3\n"), "run.yaml:1: verbose = '3': expected true or false (log more)");
  EXPECT_EQ(load_error("gamma: [1]\n"), "run.yaml:1: gamma = (a list): expected a number in [0, 1] (discount)");
  EXPECT_EQ(load_error("optimizer: 3\n"), "run.yaml:1: 'optimizer' must be a mapping of keys to values");
  EXPECT_EQ(load_error("buttons: ATTACK\n"),
            "run.yaml:1: buttons = 'ATTACK': expected a list of: ATTACK, TURN_LEFT, TURN_RIGHT (buttons in order)");
  EXPECT_EQ(load_error("threads:\n"), "run.yaml:1: threads = (nothing): expected an integer ≥ 1 (worker threads)");
}

TEST_F(ConfigTest, OutOfRangeValuesAreRejected) {
  EXPECT_EQ(load_error("threads: -1\n"), "run.yaml:1: threads = -1: expected an integer ≥ 1 (worker threads)");
  EXPECT_EQ(load_error("threads: 99999999999\n"),
            "run.yaml:1: threads = 99999999999: expected an integer ≥ 1 (worker threads)");
  EXPECT_EQ(load_error("seed: -3\n"), "run.yaml:1: seed = -3: expected a non-negative integer (run seed)");
  EXPECT_EQ(load_error("optimizer:\n  lr: 0\n"),
            "run.yaml:2: optimizer.lr = 0: expected a number in (0, 1] (learning rate)");
  EXPECT_EQ(load_error("gamma: nan\n"), "run.yaml:1: gamma = nan: expected a number in [0, 1] (discount)");
  EXPECT_EQ(load_error("weights: [1, -2]\n"),
            "run.yaml:1: weights = -2: expected a list of numbers ≥ 0 (fixed utility weights)");
}

TEST_F(ConfigTest, ChoicesSuggestTheClosest) {
  EXPECT_EQ(load_error("optimizer:\n  kind: adma\n"),
            "run.yaml:2: optimizer.kind = 'adma': did you mean 'adam'? expected one of: adam, rmsprop");
  EXPECT_EQ(load_error("optimizer:\n  kind: sgd\n"),
            "run.yaml:2: optimizer.kind = 'sgd': expected one of: adam, rmsprop (optimizer)");
}

TEST_F(ConfigTest, FailedListLeavesTheFieldUntouched) {
  load_error("buttons: [TURN_LEFT, JUMP]\n");
  EXPECT_EQ(config_.buttons, std::vector<std::string>{"ATTACK"});
}

TEST_F(ConfigTest, SyntaxErrorNamesTheLine) {
  const std::string message = load_error("threads: 2\noptimizer: [1, 2\n");
  EXPECT_EQ(message.rfind("run.yaml:", 0), 0U) << message;
  EXPECT_NE(message.find("YAML syntax error"), std::string::npos) << message;
}

TEST_F(ConfigTest, OverridesSetNestedKeys) {
  apply_override(schema_, "optimizer.lr=0.5");
  apply_override(schema_, "buttons=[TURN_RIGHT]");
  apply_override(schema_, "verbose=true");
  EXPECT_DOUBLE_EQ(config_.optimizer.lr, 0.5);
  EXPECT_EQ(config_.buttons, std::vector<std::string>{"TURN_RIGHT"});
  EXPECT_TRUE(config_.verbose);
}

TEST_F(ConfigTest, BadOverridesNameTheOverride) {
  EXPECT_EQ(override_error("threads"), "--set threads: expected key=value, e.g. --set seed=3");
  EXPECT_EQ(
      override_error("optimizer.lrr=1"),
      "--set optimizer.lrr=1: unknown key 'optimizer.lrr'; did you mean 'optimizer.lr'?; allowed in 'optimizer': lr, "
      "kind");
  EXPECT_EQ(override_error("optimizer=1"),
            "--set optimizer=1: 'optimizer' is a section; set one of its keys: lr, kind");
  EXPECT_EQ(override_error("threads.x=1"), "--set threads.x=1: 'threads' is a value, not a section");
  // A section's key given without its section: the hint names where it lives.
  EXPECT_NE(override_error("kind=adam").find("unknown key 'kind'; did you mean 'optimizer.kind'?"), std::string::npos)
      << override_error("kind=adam");
  EXPECT_EQ(override_error("threads=0"), "--set threads=0: threads = 0: expected an integer ≥ 1 (worker threads)");
}

TEST_F(ConfigTest, ResolvedConfigRoundTrips) {
  load_yaml_string("threads: 3\ngamma: 0.123456789\nbuttons: [TURN_LEFT]\noptimizer:\n  kind: rmsprop\n", "run.yaml",
                   schema_);
  const std::string yaml = to_yaml(schema_);
  EXPECT_NE(yaml.find("threads: 3  # worker threads\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("optimizer:  # optimizer settings\n  lr: 0.0001  # learning rate\n"), std::string::npos) << yaml;

  RunConfig reloaded;
  ConfigSchema schema;
  reloaded.describe(schema);
  load_yaml_string(yaml, "resolved.yaml", schema);
  EXPECT_EQ(reloaded.threads, 3);
  EXPECT_EQ(reloaded.gamma, config_.gamma);
  EXPECT_EQ(reloaded.buttons, config_.buttons);
  EXPECT_EQ(reloaded.weights, config_.weights);
  EXPECT_EQ(reloaded.optimizer.kind, "rmsprop");
  EXPECT_EQ(to_yaml(schema), yaml);
}

TEST_F(ConfigTest, MissingFileIsAConfigError) {
  try {
    load_yaml_file("/nonexistent/run.yaml", schema_);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/run.yaml: cannot open config file; check the path");
    EXPECT_EQ(e.exit_code(), kExitBadInput);
  }
}

TEST(ConfigSchema, IntegerListsAreCheckedElementByElement) {
  std::vector<std::int64_t> sizes = {64, 64};
  ConfigSchema schema;
  schema.add("sizes", &sizes, "layer sizes").min(1);
  load_yaml_string("sizes: [128, 32, 8]\n", "net.yaml", schema);
  EXPECT_EQ(sizes, (std::vector<std::int64_t>{128, 32, 8}));
  try {
    load_yaml_string("sizes: [128, 0.5]\n", "net.yaml", schema);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "net.yaml:1: sizes = '0.5': expected a list of integers ≥ 1 (layer sizes)");
  }
  EXPECT_NE(to_yaml(schema).find("sizes: [128, 32, 8]  # layer sizes"), std::string::npos);
}

// Hostile or careless YAML is refused with one located line instead of being merged, expanded or cut short.
TEST_F(ConfigTest, DuplicateKeysSecondDocumentsAliasesAndComplexKeysAreRefused) {
  EXPECT_EQ(load_error("threads: 2\nthreads: 3\n"),
            "run.yaml:2: key 'threads' appears twice in the same mapping; keep one");
  EXPECT_EQ(load_error("optimizer:\n  lr: 0.1\noptimizer:\n  kind: adam\n"),
            "run.yaml:3: key 'optimizer' appears twice in the same mapping; keep one");
  EXPECT_EQ(load_error("threads: 2\n---\nthreads: 3\n"),
            "run.yaml:2: a second YAML document ('---'); give one document per file");
  EXPECT_NE(load_error("a: &x 1\nthreads: *x\n").find("anchors and aliases are not supported"), std::string::npos);
  EXPECT_EQ(load_error("? [a, b]\n: 1\n"),
            "run.yaml:1: a mapping key that is a list or a mapping; keys must be plain names");
  EXPECT_EQ(load_error("? {a: 1}\n: 1\n"),
            "run.yaml:1: a mapping key that is a list or a mapping; keys must be plain names");
  std::string deep;
  for (int i = 0; i < 40; ++i) deep = "[" + deep + "]";
  EXPECT_NE(load_error("weights: " + deep + "\n").find("nested deeper than 32 levels"), std::string::npos);
  EXPECT_EQ(config_.threads, 1);  // nothing was applied
}

TEST_F(ConfigTest, ListsAreBounded) {
  std::string list = "weights: [";
  for (int i = 0; i < 300; ++i) list += "1, ";
  list += "1]\n";
  EXPECT_EQ(load_error(list),
            "run.yaml:1: weights: a list of 301 items; at most 256 are allowed (fixed utility weights)");
  EXPECT_EQ(config_.weights.size(), 2U);
}

TEST_F(ConfigTest, StringsWithControlCharactersAreRefused) {
  EXPECT_EQ(load_error("optimizer:\n  kind: \"ad\\nam\"\n"),
            "run.yaml:2: optimizer.kind = 'ad\\nam': contains a control character; remove it");
  EXPECT_NE(override_error("optimizer.kind=a\x1b[2Jb").find("contains a control character"), std::string::npos);
}

TEST_F(ConfigTest, FilesThatAreNotRegularOrTooBigAreRefusedBeforeReading) {
  try {
    load_yaml_file("/dev/zero", schema_);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero: is not a regular file"), std::string::npos) << e.what();
  }
  try {
    load_yaml_file("/tmp", schema_);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp: is not a regular file (a directory)"), std::string::npos) << e.what();
  }
  const std::string big = ::testing::TempDir() + "ivrl-big-config.yaml";
  {
    std::ofstream out(big);
    out << "# " << std::string(kMaxConfigFileBytes, 'x') << "\n";
  }
  try {
    load_yaml_file(big, schema_);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("more than the 1048576 allowed"), std::string::npos) << e.what();
  }
  std::remove(big.c_str());
}

TEST_F(ConfigTest, AssignedFieldsNameWhereTheyCameFrom) {
  load_yaml_string("threads: 2\noptimizer:\n  lr: 0.5\n", "preset.yaml", schema_);
  forget_assignments(schema_);
  load_yaml_string("steps: 10\n", "user.yaml", schema_);
  apply_override(schema_, "optimizer.kind=rmsprop");
  const std::vector<AssignedField> assigned = assigned_fields(schema_);
  ASSERT_EQ(assigned.size(), 2U);
  EXPECT_EQ(assigned[0].key, "steps");
  EXPECT_EQ(assigned[0].source, "user.yaml:1");
  EXPECT_EQ(assigned[1].key, "optimizer.kind");
  EXPECT_EQ(assigned[1].source, "--set optimizer.kind=rmsprop");
  EXPECT_EQ(config_.threads, 2);  // forgetting keeps the values
}

TEST_F(ConfigTest, PlainYamlLeavesTheDocsOut) {
  EXPECT_EQ(to_plain_yaml(schema_).find('#'), std::string::npos);
  EXPECT_NE(to_yaml(schema_).find("# worker threads"), std::string::npos);
}

TEST(ClosestMatch, FindsNearbyWordsOnly) {
  EXPECT_EQ(closest_match("gama", {"gamma", "lr"}), "gamma");
  EXPECT_EQ(closest_match("xyz", {"gamma", "lr"}), "");
}

// A megabyte key in a hostile config built a megabyte-by-key-length table per candidate (seconds, 400 MB)
// and came back whole in the message.
TEST_F(ConfigTest, AHugeUnknownKeyIsAnsweredAtOnceAndShortened) {
  const std::string key(1 << 20, 'k');
  EXPECT_EQ(closest_match(key, {"gamma", "lr"}), "");
  EXPECT_EQ(load_error("? " + key + "\n: 1\n"), "run.yaml:1: unknown key '" + std::string(100, 'k') +
                                                    "...'; allowed at the top level: threads, steps, seed, gamma, "
                                                    "verbose, buttons, weights, optimizer");
}

TEST(ConfigSchema, DuplicateKeysAreAProgrammingError) {
  int a = 0;
  ConfigSchema schema;
  schema.add("a", &a, "first");
  EXPECT_THROW(schema.add("a", &a, "again"), std::logic_error);
  EXPECT_THROW(schema.add("b.c", &a, "dotted"), std::logic_error);
}

}  // namespace
}  // namespace ivrl
