#include "envs/frame_pipeline.h"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstring>

#include "core/config.h"
#include "core/error.h"
#include "envs/gray.h"

namespace ivrl::envs {

void FrameCrop::describe(ConfigSchema& schema) {
  schema.add("top", &top, "fraction of the height removed at the top").min(0).max(0.95);
  schema.add("bottom", &bottom, "fraction of the height removed at the bottom (paper: 1/12)").min(0).max(0.95);
  schema.add("left", &left, "fraction of the width removed on the left (paper: 3/32)").min(0).max(0.95);
  schema.add("right", &right, "fraction of the width removed on the right (paper: 3/32)").min(0).max(0.95);
}

void FramePipelineConfig::describe(ConfigSchema& schema) {
  schema.add("enabled", &enabled, "preprocess pixel observations (gray, crop, resize, stack)");
  schema.add("gray", &gray, "convert RGB frames to gray");
  schema.section("crop", &crop, "crop before resizing, as fractions of the frame");
  schema.add("width", &width, "output width").min(8).max(4096);
  schema.add("height", &height, "output height").min(8).max(4096);
  schema.add("stack", &stack, "frames stacked, oldest first").min(1).max(64);
}

FramePipelineEnv::FramePipelineEnv(std::unique_ptr<Env> inner, const FramePipelineConfig& config)
    : inner_(std::move(inner)), config_(config) {
  const EnvSpec& in = inner_->spec();
  if (in.obs_type != ObsType::kPixels || in.obs_shape.size() != 3) {
    throw EnvError(fmt::format("frame pipeline: env '{}' has no pixel observation; disable env.frames", in.name));
  }
  in_channels_ = in.obs_shape[0];
  in_height_ = in.obs_shape[1];
  in_width_ = in.obs_shape[2];
  if (in_channels_ != 1 && in_channels_ != 3) {
    throw EnvError(fmt::format("frame pipeline: {} channels; only 1 (gray) or 3 (rgb) are supported", in_channels_));
  }
  const FrameCrop& crop = config.crop;
  crop_x_ = static_cast<int>(std::lround(in_width_ * crop.left));
  crop_y_ = static_cast<int>(std::lround(in_height_ * crop.top));
  crop_w_ = in_width_ - crop_x_ - static_cast<int>(std::lround(in_width_ * crop.right));
  crop_h_ = in_height_ - crop_y_ - static_cast<int>(std::lround(in_height_ * crop.bottom));
  if (crop_w_ < 1 || crop_h_ < 1) {
    throw EnvError(fmt::format("env.frames.crop leaves {}x{} of a {}x{} frame; crop less", crop_w_, crop_h_, in_width_,
                               in_height_));
  }
  inner_->set_read_window(PixelWindow{crop_x_, crop_y_, crop_w_, crop_h_});  // the rest is never read
  out_channels_ = (config.gray || in_channels_ == 1) ? 1 : 3;
  inner_gray_ = in_channels_ == 3 && out_channels_ == 1 && inner_->set_read_gray();  // only the gray is read
  frame_bytes_ = static_cast<std::size_t>(out_channels_) * static_cast<std::size_t>(config.height) *
                 static_cast<std::size_t>(config.width);
  spec_ = in;
  spec_.obs_shape = {out_channels_ * config.stack, config.height, config.width};
  spec_.frame_stack = config.stack;
  const std::size_t in_plane = static_cast<std::size_t>(in_height_) * static_cast<std::size_t>(in_width_);
  raw_.resize(in.obs_bytes());
  if (in_channels_ == 3 && out_channels_ == 1 && !inner_gray_) gray_.resize(in_plane);
  // The area kernel whenever an axis shrinks: cv::resize averages areas only when both do (with one axis
  // enlarged it takes 2 of the shrinking axis's pixels, so a thin bar can vanish).
  if (crop_w_ >= config.width || crop_h_ >= config.height) {
    shrink_ = std::make_unique<AreaResizer>(crop_w_, crop_h_, config.width, config.height);
  }
  stack_.resize(frame_bytes_ * static_cast<std::size_t>(config.stack));
}

void FramePipelineEnv::resize_plane(const std::uint8_t* plane, std::uint8_t* out) {
  const auto stride = static_cast<std::size_t>(in_width_);
  const std::uint8_t* crop = plane + static_cast<std::size_t>(crop_y_) * stride + static_cast<std::size_t>(crop_x_);
  if (shrink_) {
    shrink_->resize(crop, stride, out);
    return;
  }
  const cv::Mat src(crop_h_, crop_w_, CV_8UC1, const_cast<std::uint8_t*>(crop), stride);
  cv::Mat dst(config_.height, config_.width, CV_8UC1, out);
  cv::resize(src, dst, dst.size(), 0, 0, cv::INTER_AREA);
}

void FramePipelineEnv::process_into(std::size_t slot) {
  std::uint8_t* dst = stack_.data() + slot * frame_bytes_;
  if (in_channels_ == 1 || inner_gray_) {  // a gray frame, or an RGB env's own gray in its first plane
    resize_plane(raw_.data(), dst);
    return;
  }
  const std::size_t plane = static_cast<std::size_t>(in_height_) * static_cast<std::size_t>(in_width_);
  if (out_channels_ == 1) {
    // Gray straight from the planar channels over the crop only, cv::cvtColor's to the bit (a test compares
    // them).
    for (int y = crop_y_; y < crop_y_ + crop_h_; ++y) {
      const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(in_width_);
      const std::uint8_t* r = raw_.data() + row;
      const std::uint8_t* g = r + plane;
      const std::uint8_t* b = g + plane;
      std::uint8_t* out = gray_.data() + row;
      for (int x = crop_x_; x < crop_x_ + crop_w_; ++x) {
        out[x] = gray_of_rgb(r[x], g[x], b[x]);
      }
    }
    resize_plane(gray_.data(), dst);
    return;
  }
  const std::size_t out_plane = static_cast<std::size_t>(config_.height) * static_cast<std::size_t>(config_.width);
  for (std::size_t c = 0; c < 3; ++c) resize_plane(raw_.data() + c * plane, dst + c * out_plane);
}

void FramePipelineEnv::write_stack(ObsSlot obs) const {
  const auto k = static_cast<std::size_t>(config_.stack);
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t ring = (newest_ + 1 + i) % k;  // oldest first
    std::memcpy(obs.data() + i * frame_bytes_, stack_.data() + ring * frame_bytes_, frame_bytes_);
  }
}

void FramePipelineEnv::reset(std::uint64_t seed, ObsSlot obs) {
  inner_->reset(seed, ObsSlot(raw_.data(), raw_.size()));
  newest_ = 0;
  process_into(0);
  for (std::size_t i = 1; i < static_cast<std::size_t>(config_.stack); ++i) {
    std::memcpy(stack_.data() + i * frame_bytes_, stack_.data(), frame_bytes_);
  }
  write_stack(obs);
}

StepResult FramePipelineEnv::step(int action, ObsSlot obs) {
  const StepResult result = inner_->step(action, ObsSlot(raw_.data(), raw_.size()));
  newest_ = (newest_ + 1) % static_cast<std::size_t>(config_.stack);
  process_into(newest_);
  write_stack(obs);
  return result;
}

}  // namespace ivrl::envs
