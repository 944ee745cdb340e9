#pragma once
// The frame pipeline of the DQN/A2C papers as an Env wrapper: optional gray conversion, a crop (the paper
// drops the bottom 1/12 and 3/32 of the width on each side), an INTER_AREA resize (84×84) and a stack of
// the last k frames (reset fills the stack with the first frame). Shrinking uses the fixed-point area kernel
// of envs/area_resize.h (OpenCV's INTER_AREA within one grey level), enlarging cv::resize's INTER_AREA; both
// write into preallocated buffers, copied oldest frame first into the caller's observation slot: no
// allocation per step. The inner env is told that only the crop is read (Env::set_read_window), so the
// game renders only that window.

#include <memory>
#include <vector>

#include "envs/area_resize.h"
#include "envs/env.h"

namespace ivrl {
class ConfigSchema;
}

namespace ivrl::envs {

struct FrameCrop {
  double top = 0;     ///< fraction of the height removed at the top
  double bottom = 0;  ///< fraction of the height removed at the bottom
  double left = 0;    ///< fraction of the width removed on the left
  double right = 0;   ///< fraction of the width removed on the right

  void describe(ConfigSchema& schema);
};

struct FramePipelineConfig {
  bool enabled = false;  ///< wrap pixel envs in the pipeline
  bool gray = true;      ///< convert RGB frames to one gray channel (BT.601 luma)
  FrameCrop crop;        ///< applied before resizing
  int width = 84;        ///< output width
  int height = 84;       ///< output height
  int stack = 4;         ///< frames stacked along the channel axis, oldest first

  void describe(ConfigSchema& schema);
};

class FramePipelineEnv final : public Env {
 public:
  /// Wraps `inner` (a pixel env, [C, H, W] uint8 with C = 1 or 3). Throws EnvError for a vector env or a
  /// crop that leaves nothing.
  FramePipelineEnv(std::unique_ptr<Env> inner, const FramePipelineConfig& config);

  const EnvSpec& spec() const override { return spec_; }
  void reset(std::uint64_t seed, ObsSlot obs) override;
  StepResult step(int action, ObsSlot obs) override;
  const Env& inner() const { return *inner_; }

 private:
  /// Processes raw_ into stack slot `slot`.
  void process_into(std::size_t slot);
  /// Resizes the crop of one full-frame plane `plane` ([in_height, in_width]) into the output plane `out`.
  void resize_plane(const std::uint8_t* plane, std::uint8_t* out);
  /// Copies the stack into `obs`, oldest first.
  void write_stack(ObsSlot obs) const;

  std::unique_ptr<Env> inner_;
  FramePipelineConfig config_;
  EnvSpec spec_;
  int in_channels_;
  int in_height_;
  int in_width_;
  int out_channels_;                     ///< channels of one processed frame (1 gray, 3 rgb)
  std::size_t frame_bytes_;              ///< bytes of one processed frame
  std::vector<std::uint8_t> raw_;        ///< the inner env's frame
  std::vector<std::uint8_t> gray_;       ///< gray conversion of an RGB frame
  bool inner_gray_ = false;              ///< the inner env writes the gray of its RGB frame into plane 0
  std::unique_ptr<AreaResizer> shrink_;  ///< the crop to the output size, when that shrinks both sides
  std::vector<std::uint8_t> stack_;      ///< `stack` processed frames, ring order
  std::size_t newest_ = 0;               ///< ring index of the newest frame
  int crop_x_ = 0;
  int crop_y_ = 0;
  int crop_w_ = 0;
  int crop_h_ = 0;
};

}  // namespace ivrl::envs
