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
  if (!raw.empty() && raw.size() <= 64 && raw.find_first_not_of(safe) == std::string::npos) EXPECT_EQ(name, raw);
}

}  // namespace
}  // namespace ivrl
