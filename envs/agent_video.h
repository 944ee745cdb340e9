#pragma once
// An MP4 of an agent at work: its view (the newest frame of each observation, scaled up) side by side with
// a panel showing the needs weights as bars, the last step's utilities, the episode score and the action,
// so a person can watch the agent's "personality".

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "envs/env_spec.h"
#include "envs/mp4_file.h"

namespace ivrl::envs {

/// What the panel shows for one frame.
struct AgentPanel {
  std::vector<float> weights;    ///< needs weights acted with, one per utility
  std::vector<float> utilities;  ///< the last step's utilities
  double score = 0;              ///< native score of the episode so far
  std::string action;            ///< the action taken, by name
  int episode = 0;               ///< 1-based
  std::int64_t step = 0;         ///< agent step within the episode
};

class AgentVideoWriter {
 public:
  /// Opens `path` for observations shaped like `spec`'s (pixels), whose frames have `frame_channels`
  /// channels (1 gray or 3 planar RGB; the newest frame is the last one of a stack). Throws IoError or
  /// EnvError naming the path or env. Frames go to a temporary beside `path`
  /// (envs/mp4_file.h) until finish(); without it nothing is left at `path`.
  AgentVideoWriter(const std::string& path, const EnvSpec& spec, int frame_channels, double fps);
  ~AgentVideoWriter();
  AgentVideoWriter(const AgentVideoWriter&) = delete;
  AgentVideoWriter& operator=(const AgentVideoWriter&) = delete;

  /// Appends one frame: `observation` ([C, H, W] uint8) with `panel`.
  void write(const std::uint8_t* observation, const AgentPanel& panel);
  int frames() const { return file_->frames(); }
  /// Closes the video and puts it at its path once complete. Throws IoError.
  void finish();
  /// The size of each video frame.
  int width() const { return view_width_ + kPanelWidth; }
  int height() const { return frame_height_; }

  static constexpr int kPanelWidth = 320;

 private:
  std::unique_ptr<Mp4File> file_;  // made once the env is known to have pixels
  std::vector<std::string> utility_names_;
  int channels_, height_, width_, frame_channels_;
  int view_width_, view_height_;
  int frame_height_;  ///< the view's, or taller when the panel's K utilities need it (even)
};

}  // namespace ivrl::envs
