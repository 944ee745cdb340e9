#include "core/yaml_document.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace ivrl {
namespace {

std::string yaml_error(const std::string& text, const YamlLimits& limits = {}) {
  try {
    parse_yaml_document(text, "f.yaml", limits);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlDocument, PlainDocumentsParse) {
  const YAML::Node node = parse_yaml_document("a: 1\nb: [x, y]\nc: {d: 2}\n", "f.yaml");
  EXPECT_EQ(node["b"][1].as<std::string>(), "y");
  EXPECT_TRUE(parse_yaml_document("", "f.yaml").IsNull());
  EXPECT_EQ(yaml_error("---\na: 1\n"), "");  // one explicit document is fine
}

TEST(YamlDocument, HostileShapesAreRefusedWithTheirLine) {
  EXPECT_EQ(yaml_error("a: 1\nb:\n  c: 1\n  c: 2\n"), "f.yaml:4: key 'c' appears twice in the same mapping; keep one");
  EXPECT_EQ(yaml_error("a: 1\n---\na: 2\n"), "f.yaml:2: a second YAML document ('---'); give one document per file");
  EXPECT_NE(yaml_error("a: &x [1, 2]\nb: *x\n").find("f.yaml:1: an anchor"), std::string::npos);
  EXPECT_NE(yaml_error("? [1]\n: 2\n").find("keys must be plain names"), std::string::npos);
  EXPECT_NE(yaml_error("a: [1, 2, 3, 4]\n", YamlLimits{32, 4}).find("more than 4 YAML nodes"), std::string::npos);
  EXPECT_NE(yaml_error("a: [[[1]]]\n", YamlLimits{3, 100}).find("nested deeper than 3 levels"), std::string::npos);
  EXPECT_NE(yaml_error("a: [1, 2\n").find("YAML syntax error"), std::string::npos);
  // The "billion laughs": refused at its first anchor, never expanded.
  std::string bomb = "a: &a [x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'j'; ++c) {
    bomb += std::string(1, c) + ": &" + std::string(1, c) + " [*" + std::string(1, static_cast<char>(c - 1)) + ", *" +
            std::string(1, static_cast<char>(c - 1)) + "]\n";
  }
  EXPECT_NE(yaml_error(bomb).find("f.yaml:1: an anchor"), std::string::npos);
  // Tags would be ignored while they seem to say something (batch_size: !!float 32).
  EXPECT_EQ(yaml_error("a: 1\nb: !!float 32\n"),
            "f.yaml:2: a YAML tag ('tag:yaml.org,2002:float'); tags are not supported, write the plain value");
  EXPECT_NE(yaml_error("a: !!str 0.1\n").find("a YAML tag"), std::string::npos);
  EXPECT_NE(yaml_error("a: !custom [1]\n").find("a YAML tag ('!custom')"), std::string::npos);
  EXPECT_EQ(yaml_error("a: \"quoted\"\nb: 'single'\nc: [x]\n"), "");  // quoted and plain nodes are fine
}

}  // namespace
}  // namespace ivrl
