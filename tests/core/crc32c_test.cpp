#include "core/crc32c.h"

#include <gtest/gtest.h>

#include <string>

namespace ivrl {
namespace {

TEST(Crc32c, MatchesTheStandardCheckValues) {
  EXPECT_EQ(crc32c("123456789"), 0xE3069283U);  // the CRC-32C check value (RFC 3720)
  EXPECT_EQ(crc32c(""), 0U);
  const std::string zeros(32, '\0');
  EXPECT_EQ(crc32c(zeros), 0x8A9136AAU);  // RFC 3720 B.4: 32 bytes of zeros
  const std::string ones(32, '\xff');
  EXPECT_EQ(crc32c(ones), 0x62A8AB43U);  // RFC 3720 B.4: 32 bytes of 0xFF
}

TEST(Crc32c, ContinuesAcrossChunks) {
  const std::string text = "innate values drive the agent";
  const std::uint32_t whole = crc32c(text);
  const std::uint32_t head = crc32c(text.data(), 10);
  EXPECT_EQ(crc32c(text.data() + 10, text.size() - 10, head), whole);
}

TEST(Crc32c, MaskIsTfRecordsRotateAndAdd) {
  EXPECT_EQ(mask_crc(0U), 0xA282EAD8U);
  EXPECT_EQ(mask_crc(0x00008000U), 0xA282EAD9U);  // bit 15 rotates to bit 0
}

}  // namespace
}  // namespace ivrl
