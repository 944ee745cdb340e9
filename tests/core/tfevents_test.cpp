#include "core/tfevents.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "core/crc32c.h"
#include "core/error.h"
#include "core/files.h"
#include "tests/test_support.h"

namespace ivrl {
namespace {

using ivrl::testing::ScratchDir;

std::string only_file(const ScratchDir& dir) {
  std::string path;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) path = entry.path().string();
  return path;
}

TEST(TfEvents, ScalarsRoundTripThroughTheFileWithCheckedCrcs) {
  ScratchDir dir;
  {
    TfEventWriter writer(dir.path().string());
    writer.write_scalars(1000, {{"score_mean", 1.5F}, {"needs_kills", 0.25F}});
    writer.write_scalars(2000, {{"score_mean", -3.0F}});
  }
  const std::string path = only_file(dir);
  EXPECT_NE(path.find("events.out.tfevents."), std::string::npos);
  const std::vector<TfEvent> events = read_tf_events(path);
  ASSERT_EQ(events.size(), 3U);
  EXPECT_EQ(events[0].file_version, "brain.Event:2");
  EXPECT_GT(events[0].wall_time, 1.6e9);
  EXPECT_EQ(events[1].step, 1000);
  ASSERT_EQ(events[1].scalars.size(), 2U);
  EXPECT_EQ(events[1].scalars[0].first, "score_mean");
  EXPECT_FLOAT_EQ(events[1].scalars[0].second, 1.5F);
  EXPECT_EQ(events[1].scalars[1].first, "needs_kills");
  EXPECT_FLOAT_EQ(events[1].scalars[1].second, 0.25F);
  EXPECT_EQ(events[2].step, 2000);
  EXPECT_FLOAT_EQ(events[2].scalars[0].second, -3.0F);
}

TEST(TfEvents, RecordFramingIsLengthCrcPayloadCrc) {
  const std::string record = tf_record("abc");
  ASSERT_EQ(record.size(), 8U + 4U + 3U + 4U);
  EXPECT_EQ(record.substr(0, 8), std::string("\x03\0\0\0\0\0\0\0", 8));
  std::uint32_t length_crc = 0;
  std::uint32_t data_crc = 0;
  std::memcpy(&length_crc, record.data() + 8, 4);
  std::memcpy(&data_crc, record.data() + 15, 4);
  EXPECT_EQ(length_crc, mask_crc(crc32c(record.data(), 8)));
  EXPECT_EQ(data_crc, mask_crc(crc32c("abc")));
}

TEST(TfEvents, EncodesTheEventFieldsAsProtobuf) {
  TfEvent event;
  event.wall_time = 0;
  event.step = 5;
  event.scalars = {{"a", 1.0F}};
  // wall_time (field 1, fixed64) 0; step (field 2, varint) 5; summary (field 5) { value (1) { tag (1) "a",
  // simple_value (2, fixed32) 1.0f } }.
  const std::string expected(
      "\x09\0\0\0\0\0\0\0\0\x10\x05\x2a\x0a\x0a\x08\x0a\x01"
      "a\x15\0\0\x80\x3f",
      23);
  EXPECT_EQ(encode_tf_event(event), expected);
}

TEST(TfEvents, ADamagedFileIsAnIoErrorNamingTheRecord) {
  ScratchDir dir;
  { TfEventWriter(dir.path().string()).write_scalars(7, {{"loss", 0.5F}}); }
  const std::string path = only_file(dir);
  std::string bytes = read_file(path);
  bytes[bytes.size() - 6] ^= 0x40;  // inside the last record's payload
  write_file_atomic(path, bytes);
  try {
    read_tf_events(path);
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("data CRC mismatch"), std::string::npos) << e.what();
  }
  write_file_atomic(path, bytes.substr(0, bytes.size() - 2));
  EXPECT_THROW(read_tf_events(path), IoError);
}

}  // namespace
}  // namespace ivrl
