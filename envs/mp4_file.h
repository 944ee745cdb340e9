#pragma once
// An MP4 video file being written (OpenCV's FFmpeg encoder, mp4v) through a temporary beside its path, and
// put at the path only once it reads back complete: the encoder does not report a failed write (a full
// disk, a file size limit), so a video cut short would otherwise be left at the path as if finished.

#include <memory>
#include <string>

#include "core/files.h"

namespace cv {
class Mat;
class VideoWriter;
}  // namespace cv

namespace ivrl::envs {

/// Throws UsageError unless `path` ends in .mp4 (any case), naming `flag` and the path: the writers encode
/// MP4, and the encoder picks its container from the name (out.avi would be written whole as AVI and then
/// fail the MP4 read-back, as if the disk were full).
void check_mp4_name(const std::string& path, const std::string& flag);

/// The largest side, in pixels, of a frame the MPEG-4 (mp4v) encoder takes.
inline constexpr int kMaxMp4Side = 8192;

class Mp4File {
 public:
  /// Opens a temporary beside `path` for `width` x `height` colour frames at `fps`. Throws IoError naming the
  /// path when no temporary can be made there (its directory missing: the tools check that first, with
  /// check_output_path) or the encoder cannot open it.
  Mp4File(const std::string& path, double fps, int width, int height);
  ~Mp4File();
  Mp4File(const Mp4File&) = delete;
  Mp4File& operator=(const Mp4File&) = delete;

  /// Appends one BGR frame of the size given at construction.
  void write(const cv::Mat& bgr);
  int frames() const { return frames_; }
  /// Closes the video and puts it at its path once its file holds every frame written. Throws IoError (exit 1)
  /// when it does not, leaving nothing at the path.
  void finish();

 private:
  std::string path_;
  StagedFile file_;
  std::unique_ptr<cv::VideoWriter> writer_;
  int frames_ = 0;
};

}  // namespace ivrl::envs
