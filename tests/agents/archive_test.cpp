#include "agents/archive.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "core/error.h"

namespace ivrl::agents {
namespace {

template <class T>
std::string le(T value) {
  std::string bytes(sizeof(T), '\0');
  std::memcpy(bytes.data(), &value, sizeof(T));
  return bytes;
}

std::string header() {
  return "IVRLSTAT" + le<std::uint32_t>(1);
}

// One tensor entry's bytes: kind 1, key, dtype, rank, sizes, byte count, data.
std::string tensor_entry(const std::string& key, std::uint8_t dtype, const std::vector<std::int64_t>& sizes,
                         const std::string& data) {
  std::string out = le<std::uint8_t>(1) + le<std::uint16_t>(static_cast<std::uint16_t>(key.size())) + key;
  out += le<std::uint8_t>(dtype) + le<std::uint8_t>(static_cast<std::uint8_t>(sizes.size()));
  for (const std::int64_t s : sizes) out += le<std::int64_t>(s);
  return out + le<std::uint64_t>(data.size()) + data;
}

void expect_malformed(const std::string& bytes, const std::string& fragment) {
  try {
    Archive::from_bytes(bytes);
    ADD_FAILURE() << "parsed, expected an error containing: " << fragment;
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

// The byte layout is the documented one: a root with one int32 tensor [2] and an empty child archive.
TEST(Archive, WritesTheDocumentedBytes) {
  Archive archive;
  archive.write("a", torch::tensor({7, -1}, torch::kInt32));
  archive.add_child("c");
  const std::string expected = header() + le<std::uint32_t>(2) +
                               tensor_entry("a", 4, {2}, le<std::int32_t>(7) + le<std::int32_t>(-1)) +
                               le<std::uint8_t>(2) + le<std::uint16_t>(1) + "c" + le<std::uint32_t>(0);
  EXPECT_EQ(archive.to_bytes(), expected);
}

TEST(Archive, RoundTripsEveryDtypeShapeAndNesting) {
  Archive archive;
  archive.write("f32", torch::arange(12, torch::kFloat32).view({3, 4}));
  archive.write("f64", torch::tensor({0.1, -2.5}, torch::kFloat64));
  archive.write("i64", torch::tensor({std::int64_t{1} << 40}, torch::kInt64));
  archive.write("u8", torch::tensor({0, 255}, torch::kUInt8));
  archive.write("bool", torch::tensor({true, false}));
  archive.write("half", torch::tensor({1.5}, torch::kFloat16));
  archive.write("empty", torch::empty({0, 5}));
  archive.write("scalar", torch::tensor(3.0));
  archive.write("strided", torch::arange(6, torch::kFloat32).view({2, 3}).t());  // stored contiguous
  Archive& child = archive.add_child("child");
  child.add_child("grandchild").write("x", torch::ones({2}));

  const Archive back = Archive::from_bytes(archive.to_bytes());
  EXPECT_EQ(back.keys(), archive.keys());
  for (const char* key : {"f32", "f64", "i64", "u8", "bool", "half", "empty", "scalar", "strided"}) {
    EXPECT_TRUE(torch::equal(back.tensor(key), archive.tensor(key))) << key;
    EXPECT_EQ(back.tensor(key).scalar_type(), archive.tensor(key).scalar_type()) << key;
    EXPECT_EQ(back.tensor(key).sizes(), archive.tensor(key).sizes()) << key;
  }
  EXPECT_EQ(back.tensor("strided")[0][1].item<float>(), 3.0F);
  EXPECT_TRUE(torch::equal(back.child("child").child("grandchild").tensor("x"), torch::ones({2})));
}

TEST(Archive, StoresACopy) {
  torch::Tensor t = torch::zeros({2});
  Archive archive;
  archive.write("t", t);
  t.fill_(5);
  EXPECT_EQ(archive.tensor("t").sum().item<float>(), 0.0F);
}

TEST(Archive, MissingKeysAreNamed) {
  const Archive archive;
  EXPECT_FALSE(archive.find_tensor("x").defined());
  EXPECT_THROW(
      {
        try {
          archive.tensor("weights");
        } catch (const CheckpointError& e) {
          EXPECT_STREQ(e.what(), "checkpoint has no 'weights'");
          throw;
        }
      },
      CheckpointError);
  EXPECT_THROW(archive.child("agent"), CheckpointError);
}

TEST(Archive, RefusesKeysItCannotStore) {
  Archive archive;
  EXPECT_THROW(archive.write("", torch::ones({1})), CheckpointError);
  EXPECT_THROW(archive.write("a b", torch::ones({1})), CheckpointError);
  EXPECT_THROW(archive.write(std::string(256, 'k'), torch::ones({1})), CheckpointError);
  archive.add_child("c");
  EXPECT_THROW(archive.write("c", torch::ones({1})), CheckpointError);
  EXPECT_THROW(archive.add_child("c"), CheckpointError);
}

// Every prefix of a valid file is refused with a one-line error; none crashes or allocates beyond the input.
TEST(Archive, EveryTruncationIsAnError) {
  Archive archive;
  archive.write("w", torch::arange(6, torch::kFloat32).view({2, 3}));
  archive.add_child("n").write("b", torch::tensor({true}));
  const std::string bytes = archive.to_bytes();
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    EXPECT_THROW(Archive::from_bytes(bytes.substr(0, n)), CheckpointError) << n;
  }
  expect_malformed(bytes + "x", "1 bytes after the end of the state");
}

TEST(Archive, MalformedInputsNameWhatIsWrong) {
  const std::string one_float = le<float>(1.0F);
  expect_malformed("PK\3\4 a zip", "not an ivrl state file");
  expect_malformed("IVRLSTAT" + le<std::uint32_t>(2) + le<std::uint32_t>(0), "format version 2");
  expect_malformed(header() + le<std::uint32_t>(1) + le<std::uint8_t>(3) + le<std::uint16_t>(1) + "k",
                   "entry 'k' of unknown kind 3");
  expect_malformed(
      header() + le<std::uint32_t>(2) + tensor_entry("k", 1, {1}, one_float) + tensor_entry("k", 1, {1}, one_float),
      "key 'k' twice");
  expect_malformed(header() + le<std::uint32_t>(1) + tensor_entry("k", 99, {1}, one_float), "unknown dtype 99");
  expect_malformed(header() + le<std::uint32_t>(1) + tensor_entry("k", 1, std::vector<std::int64_t>(9, 1), one_float),
                   "rank 9");
  expect_malformed(header() + le<std::uint32_t>(1) + tensor_entry("k", 1, {-1}, one_float), "negative size");
  // Sizes whose product overflows, or exceeds what the file could hold, are refused before any allocation.
  expect_malformed(
      header() + le<std::uint32_t>(1) + tensor_entry("k", 1, {std::int64_t{1} << 62, std::int64_t{1} << 62}, one_float),
      "larger than the file");
  expect_malformed(header() + le<std::uint32_t>(1) + tensor_entry("k", 1, {1000000}, one_float),
                   "larger than the file");
  // An empty tensor's other sizes: torch's strides of [0, 2^62, 2^62] overflow (it was accepted).
  expect_malformed(
      header() + le<std::uint32_t>(1) + tensor_entry("k", 1, {0, std::int64_t{1} << 62, std::int64_t{1} << 62}, ""),
      "sizes beyond any network's");
  EXPECT_EQ(Archive::from_bytes(header() + le<std::uint32_t>(1) + tensor_entry("k", 1, {0, 4, 84, 84}, ""))
                .tensor("k")
                .sizes()
                .vec(),
            (std::vector<std::int64_t>{0, 4, 84, 84}));
  expect_malformed(header() + le<std::uint32_t>(1) + tensor_entry("k", 1, {2}, one_float + "\1\1\1"),
                   "has 7 bytes for 2 elements of 4 bytes");
  expect_malformed(header() + le<std::uint32_t>(1) + tensor_entry("k", 8, {1}, "\2"), "other than 0 and 1");
  expect_malformed(header() + le<std::uint32_t>(1) + tensor_entry("a key", 1, {1}, one_float), "non-printable");
  expect_malformed(header() + le<std::uint32_t>(1) + le<std::uint8_t>(1) + le<std::uint16_t>(0), "a key of 0 bytes");
  expect_malformed(header() + le<std::uint32_t>(4000000000U), "ends inside the entry kind");
  std::string deep = header();
  for (int i = 0; i < 18; ++i) deep += le<std::uint32_t>(1) + le<std::uint8_t>(2) + le<std::uint16_t>(1) + "d";
  expect_malformed(deep + le<std::uint32_t>(0), "nested deeper than 16");
}

// Each entry costs hundreds of bytes once parsed, whatever its few bytes in the file: their number is bounded
// (2^18, ten times a checkpoint of the most envs), so a small file cannot ask for gigabytes.
TEST(Archive, AFileOfTooManyEntriesIsRefused) {
  const auto children = [](std::uint32_t n) {
    std::string bytes = header() + le<std::uint32_t>(n);
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::string key = std::to_string(i);
      bytes += le<std::uint8_t>(2) + le<std::uint16_t>(static_cast<std::uint16_t>(key.size())) + key;
      bytes += le<std::uint32_t>(0);
    }
    return bytes;
  };
  EXPECT_EQ(Archive::from_bytes(children(1U << 18U)).keys().size(), 1U << 18U);
  expect_malformed(children((1U << 18U) + 1), "more than 262144 entries");
}

}  // namespace
}  // namespace ivrl::agents
