#include "core/host_name.h"

#include <unistd.h>

#include <gtest/gtest.h>

#include <string>

namespace ivrl {
namespace {

TEST(HostName, IsThisMachinesNameAsOneSafeFileNameComponent) {
  const char* safe = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-";
  const std::string name = host_name();
  ASSERT_FALSE(name.empty());
  EXPECT_LE(name.size(), 64U);
  EXPECT_EQ(name.find_first_not_of(safe), std::string::npos) << name;
  char host[256] = {};
  ASSERT_EQ(::gethostname(host, sizeof(host) - 1), 0);
  const std::string raw(host);
  if (raw.empty()) {
    EXPECT_EQ(name, "localhost");
  } else if (raw.size() <= 64 && raw.find_first_not_of(safe) == std::string::npos) {
    EXPECT_EQ(name, raw);
  } else {
    ASSERT_GE(name.size(), 10U);  // at most 55 characters, '-' and the whole name's checksum in 8 hex digits
    EXPECT_EQ(name[name.size() - 9], '-');
  }
}

}  // namespace
}  // namespace ivrl
