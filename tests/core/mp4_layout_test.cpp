#include "core/mp4_layout.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "core/error.h"
#include "tests/test_support.h"

namespace ivrl {
namespace {

std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24U), static_cast<char>(v >> 16U), static_cast<char>(v >> 8U), static_cast<char>(v)};
}

std::string box(const std::string& type, const std::string& contents) {
  return be32(static_cast<std::uint32_t>(8 + contents.size())) + type + contents;
}

// A movie box whose one track's sample size box counts `samples` samples (version/flags, sample_size 0, count).
std::string movie(std::uint32_t samples) {
  const std::string stsz = box("stsz", be32(0) + be32(0) + be32(samples));
  return box("moov", box("mvhd", std::string(100, '\0')) +
                         box("trak", box("tkhd", std::string(84, '\0')) +
                                         box("mdia", box("minf", box("stbl", box("stts", be32(0)) + stsz)))));
}

class ReadMp4Layout : public ::testing::Test {
 protected:
  Mp4Layout layout_of(const std::string& bytes) {
    testing::write_text(dir_.file("v.mp4"), bytes);
    return read_mp4_layout(dir_.file("v.mp4"));
  }
  testing::ScratchDir dir_;
};

TEST_F(ReadMp4Layout, AFileWhoseBoxesTileItWithAMovieIsCompleteWithItsSampleCount) {
  const std::string ftyp = box("ftyp", "isom" + be32(512));
  const std::string mdat = box("mdat", std::string(1000, 'x'));
  const Mp4Layout complete = layout_of(ftyp + mdat + movie(286));
  EXPECT_TRUE(complete.complete);
  EXPECT_EQ(complete.samples, 286);
  // A 64-bit box size (size 1, then the size after the type) and a last box that runs to the end (size 0).
  const std::string large = be32(1) + "mdat" + be32(0) + be32(16 + 1000) + std::string(1000, 'x');
  EXPECT_EQ(layout_of(ftyp + movie(7) + large).samples, 7);
  // A movie box larger than 64 MiB (the old limit on what was read of it) is read box by box.
  const std::string padding = box("free", std::string(std::size_t{65} << 20U, '\0'));
  const std::string track =
      box("trak", box("mdia", box("minf", box("stbl", box("stsz", be32(0) + be32(0) + be32(9))))));
  const Mp4Layout big = layout_of(ftyp + mdat + box("moov", padding + track));
  EXPECT_TRUE(big.complete);
  EXPECT_EQ(big.samples, 9);
  EXPECT_TRUE(layout_of(ftyp + movie(7) + be32(0) + "mdat" + std::string(50, 'x')).complete);
}

TEST_F(ReadMp4Layout, AFileCutShortOrWithoutAMovieIsIncomplete) {
  const std::string ftyp = box("ftyp", "isom" + be32(512));
  const std::string mdat = box("mdat", std::string(1000, 'x'));
  const std::string whole = ftyp + mdat + movie(286);
  for (const std::size_t cut : {whole.size() - 1, whole.size() - 20, ftyp.size() + 500, ftyp.size() + 3, 5UL}) {
    EXPECT_FALSE(layout_of(whole.substr(0, cut)).complete) << cut;
  }
  EXPECT_FALSE(layout_of(ftyp + mdat).complete);                        // the movie box is written last
  EXPECT_FALSE(layout_of(ftyp + mdat + movie(3) + "x").complete);       // trailing bytes
  EXPECT_FALSE(layout_of(ftyp + be32(4) + "mdat").complete);            // a size smaller than its header
  EXPECT_FALSE(layout_of(ftyp + be32(1) + "mdat" + be32(0)).complete);  // a 64-bit size cut off
  EXPECT_FALSE(layout_of("").complete);
  const Mp4Layout no_track = layout_of(ftyp + box("moov", box("mvhd", std::string(100, '\0'))));
  EXPECT_TRUE(no_track.complete);
  EXPECT_FALSE(no_track.samples.has_value());
  // A sample size box cut short inside a movie box that is whole.
  EXPECT_FALSE(layout_of(ftyp + box("moov", box("trak", box("mdia", box("minf", box("stbl", box("stsz", be32(0))))))))
                   .samples.has_value());
}

TEST_F(ReadMp4Layout, AMissingFileIsAnIoError) {
  try {
    read_mp4_layout(dir_.file("missing.mp4"));
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.mp4: cannot open the video to check it: No such file"),
              std::string::npos)
        << e.what();
    EXPECT_EQ(e.exit_code(), kExitBadInput);
  }
}

}  // namespace
}  // namespace ivrl
