#include "core/text.h"

#include <gtest/gtest.h>

namespace ivrl {
namespace {

TEST(Text, PrintableEscapesControlCharactersOnly) {
  EXPECT_EQ(printable("plain text, ünïcode"), "plain text, ünïcode");
  EXPECT_EQ(printable("a\nb\tc\rd\x1b[2J\x7f"), "a\\nb\\tc\\rd\\x1b[2J\\x7f");
  EXPECT_EQ(printable(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_TRUE(has_control_characters("a\nb"));
  EXPECT_FALSE(has_control_characters("a b"));
}

TEST(Text, SafeNamesAreOnePathComponentAndOneCsvField) {
  for (const char* good : {"defend_the_center", "my-map.v2", "Arena2", "9lives"})
    EXPECT_TRUE(is_safe_name(good)) << good;
  for (const char* bad : {"", "..", ".hidden", "../up", "/abs", "a/b", "a,b", "a\"b", "a b", "a\nb", "-flag", "_x"}) {
    EXPECT_FALSE(is_safe_name(bad)) << bad;
  }
  EXPECT_TRUE(is_safe_name(std::string(64, 'a')));
  EXPECT_FALSE(is_safe_name(std::string(65, 'a')));
  EXPECT_FALSE(is_safe_name("abcd", 3));
}

}  // namespace
}  // namespace ivrl
