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
  /// Opens `path` for the newest frame of `spec`'s pixel observation (a stack's last frame_channels() planes),
  /// at `fps`, each pixel drawn as large as fits `target_width` (a whole multiple, at least 1). Throws EnvError
  /// when the env has no pixel observation or a side would pass 8192 pixels, IoError naming the path if the
  /// file cannot be opened. Frames go
  /// to a temporary beside `path` (envs/mp4_file.h) until finish(); without it nothing is left at `path`.
  VideoWriter(const std::string& path, const EnvSpec& spec, double fps, int target_width);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends one observation ([stack x C, H, W] uint8, C = 1 or 3 planar RGB; its newest frame is drawn).
  void write(const std::uint8_t* observation);
  int frames() const { return file_.frames(); }
  /// The video's frame size: the observation drawn scale times larger, each side rounded up to even.
  int width() const { return video_width_; }
  int height() const { return video_height_; }
  /// Closes the video and puts it at its path once complete. Throws IoError.
  void finish();

 private:
  int video_width_;
  int video_height_;
  Mp4File file_;
  int channels_;  // of one frame
  int newest_;    // the plane where the newest frame begins
  int height_;
  int width_;
  int scale_;
};

}  // namespace ivrl::envs
