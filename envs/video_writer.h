#pragma once
// Writes observations as an MP4 (OpenCV VideoWriter, mp4v), scaled up with nearest-neighbour so a person
// can watch what the agent sees.

#include <memory>
#include <string>

#include "envs/env_spec.h"
#include "envs/mp4_file.h"

namespace ivrl::envs {

class VideoWriter {
 public:
  /// Opens `path` for frames shaped like `spec`'s pixel observation, at `fps`, each pixel drawn `scale`
  /// times larger. Throws IoError naming the path if the file cannot be opened. Frames go to a temporary
  /// beside `path` (envs/mp4_file.h) until finish(); without it nothing is left at `path`.
  VideoWriter(const std::string& path, const EnvSpec& spec, double fps, int scale);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends one observation ([C, H, W] uint8, C = 1 or 3 planar RGB).
  void write(const std::uint8_t* observation);
  int frames() const { return file_.frames(); }
  /// Closes the video and puts it at its path once complete. Throws IoError.
  void finish();

 private:
  Mp4File file_;
  int channels_;
  int height_;
  int width_;
  int scale_;
};

}  // namespace ivrl::envs
