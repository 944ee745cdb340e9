#include "core/yaml_document.h"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>

#include <set>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/text.h"

namespace ivrl {

namespace {

// Checks the event stream of a YAML text: what parse_yaml_document refuses, it refuses here.
class StrictHandler : public YAML::EventHandler {
 public:
  StrictHandler(const std::string& source, const YamlLimits& limits) : source_(source), limits_(limits) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) fail(mark, "a second YAML document ('---'); give one document per file");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { value(mark, anchor, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    fail(mark, "an alias ('*name'); anchors and aliases are not supported, write the value out");
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& text) override {
    check_tag(mark, tag);
    value(mark, anchor, &text);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    check_tag(mark, tag);
    open(mark, anchor, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    check_tag(mark, tag);
    open(mark, anchor, true);
  }
  void OnMapEnd() override { close(); }
  void OnAnchor(const YAML::Mark& mark, const std::string&) override {
    fail(mark, "an anchor ('&name'); anchors and aliases are not supported, write the value out");
  }

 private:
  struct Open {
    bool mapping = false;
    bool expecting_key = true;  ///< mappings: the next node is a key
    std::set<std::string> keys;
  };

  // A node's tag: yaml-cpp reports "?" for a plain node and "!" for a quoted one; an explicit tag ("!!float",
  // "!!str") would be ignored while it seems to say something, so it is refused.
  void check_tag(const YAML::Mark& mark, const std::string& tag) const {
    if (!tag.empty() && tag != "?" && tag != "!") {
      fail(mark, fmt::format("a YAML tag ('{}'); tags are not supported, write the plain value", printable(tag)));
    }
  }

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
    throw ConfigError(fmt::format("{}:{}: {}", source_, mark.line + 1, message));
  }

  void count(const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (anchor != YAML::NullAnchor) fail(mark, "an anchor ('&name'); anchors and aliases are not supported");
    if (++nodes_ > limits_.max_nodes)
      fail(mark, fmt::format("more than {} YAML nodes; the file is too big", limits_.max_nodes));
  }

  // A scalar or null: a key of the enclosing mapping or a value.
  void value(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string* text) {
    count(mark, anchor);
    if (stack_.empty() || !stack_.back().mapping) return;
    Open& map = stack_.back();
    if (map.expecting_key) {
      const std::string key = text != nullptr ? *text : "";
      if (text == nullptr) fail(mark, "an empty mapping key; give every value a name");
      if (!map.keys.insert(key).second)
        fail(mark, fmt::format("key '{}' appears twice in the same mapping; keep one", key));
    }
    map.expecting_key = !map.expecting_key;
  }

  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool mapping) {
    count(mark, anchor);
    if (!stack_.empty() && stack_.back().mapping) {
      if (stack_.back().expecting_key)
        fail(mark, "a mapping key that is a list or a mapping; keys must be plain names");
      stack_.back().expecting_key = true;  // this container is the value; a key comes after it
    }
    if (stack_.size() >= limits_.max_depth) fail(mark, fmt::format("nested deeper than {} levels", limits_.max_depth));
    stack_.push_back(Open{mapping, true, {}});
  }

  void close() {
    if (!stack_.empty()) stack_.pop_back();
  }

  const std::string& source_;
  const YamlLimits& limits_;
  std::vector<Open> stack_;
  std::size_t documents_ = 0;
  std::size_t nodes_ = 0;
};

}  // namespace

YAML::Node parse_yaml_document(const std::string& text, const std::string& source, const YamlLimits& limits) {
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    StrictHandler handler(source, limits);
    while (parser.HandleNextDocument(handler)) {
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(
        fmt::format("{}:{}: YAML syntax error: {}; fix the file's syntax", source, e.mark.line + 1, e.msg));
  }
}

}  // namespace ivrl
