#pragma once
// The box structure of an MP4 file, read to check that a video was written completely: an encoder that
// cannot write (a full disk, a file size limit) does not say so, and leaves a file cut short.

#include <cstdint>
#include <optional>
#include <string>

namespace ivrl {

/// What an MP4 file's boxes say about it.
struct Mp4Layout {
  bool complete = false;  ///< its top-level boxes end exactly at the end of the file, and one is the movie (moov)
  /// sample_count of the first track's sample size box (stsz); nullopt when the movie has no such box
  std::optional<std::int64_t> samples;
};

/// Reads the layout of the MP4 file at `path` from its box headers, box by box (a few bytes at a time, whatever
/// the size of its boxes). Throws IoError when the file cannot be read.
Mp4Layout read_mp4_layout(const std::string& path);

}  // namespace ivrl
