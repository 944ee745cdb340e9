#pragma once
// Writes observations as an MP4 (OpenCV VideoWriter, mp4v), scaled up with nearest-neighbour so a person
// can watch what the agent sees.

#include <memory>
#include <string>

#include "core/files.h"
#include "envs/env_spec.h"

namespace cv {
class VideoWriter;
}

namespace ivrl::envs {

class VideoWriter {
 public:
  /// Opens `path` for frames shaped like `spec`'s pixel observation, at `fps`, each pixel drawn `scale`
  /// times larger. Throws IoError naming the path if the file cannot be opened. Frames go to a temporary
  /// beside `path` (core/files.h StagedFile) until finish(); without it nothing is left at `path`.
  VideoWriter(const std::string& path, const EnvSpec& spec, double fps, int scale);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends one observation ([C, H, W] uint8, C = 1 or 3 planar RGB).
  void write(const std::uint8_t* observation);
  int frames() const { return frames_; }
  /// Closes the video and puts it at its path. Throws IoError.
  void finish();

 private:
  StagedFile file_;
  std::unique_ptr<cv::VideoWriter> writer_;
  int channels_;
  int height_;
  int width_;
  int scale_;
  int frames_ = 0;
};

}  // namespace ivrl::envs
