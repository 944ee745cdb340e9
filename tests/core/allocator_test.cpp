#include "core/allocator.h"

#include <gtest/gtest.h>

namespace ivrl {
namespace {

TEST(Allocator, GlibcAcceptsThePolicy) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer replaces malloc; mallopt does not apply";
#else
  EXPECT_TRUE(configure_allocator());
#endif
}

}  // namespace
}  // namespace ivrl
