#include "envs/video_writer.h"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <vector>

#include "core/error.h"

namespace ivrl::envs {

namespace {

// Throws EnvError unless `spec` has a pixel observation of one or three channels a frame to record.
const EnvSpec& checked(const EnvSpec& spec) {
  if (spec.obs_type != ObsType::kPixels || spec.obs_shape.size() != 3 ||
      (spec.frame_channels() != 1 && spec.frame_channels() != 3)) {
    throw EnvError(fmt::format("--video: env '{}' has no pixel observation to record", spec.name));
  }
  return spec;
}

// How many times larger each pixel is drawn: the largest whole multiple of the width within `target_width`.
int scale_for(const EnvSpec& spec, int target_width) {
  return std::max(1, target_width / checked(spec).obs_shape[2]);
}

// The video frame's side along `axis` (1 rows, 2 columns): each pixel drawn scale_for times larger, rounded up
// to even for the encoder (the extra row or column is black). Throws EnvError past kMaxMp4Side.
int scaled_side(const EnvSpec& spec, std::size_t axis, int target_width) {
  const auto side = static_cast<long long>(checked(spec).obs_shape[axis]) * scale_for(spec, target_width);
  if (side > kMaxMp4Side) {
    throw EnvError(
        fmt::format("--video: a frame of {} x {} pixels drawn {}x is larger than the {} pixels a side an "
                    "MPEG-4 video holds; record a smaller observation (env.frames.width, height)",
                    spec.obs_shape[2], spec.obs_shape[1], scale_for(spec, target_width), kMaxMp4Side));
  }
  return static_cast<int>(side + side % 2);
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, const EnvSpec& spec, double fps, int target_width)
    : video_width_(scaled_side(spec, 2, target_width)),
      video_height_(scaled_side(spec, 1, target_width)),
      file_(path, fps, video_width_, video_height_),
      scale_(scale_for(spec, target_width)) {
  channels_ = spec.frame_channels();
  newest_ = spec.obs_shape[0] - channels_;
  height_ = spec.obs_shape[1];
  width_ = spec.obs_shape[2];
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::finish() {
  file_.finish();
}

void VideoWriter::write(const std::uint8_t* observation) {
  const std::size_t plane = static_cast<std::size_t>(height_) * static_cast<std::size_t>(width_);
  observation += static_cast<std::size_t>(newest_) * plane;
  cv::Mat bgr;
  if (channels_ == 1) {
    const cv::Mat gray(height_, width_, CV_8UC1, const_cast<std::uint8_t*>(observation));
    cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
  } else {
    std::vector<cv::Mat> planes = {
        cv::Mat(height_, width_, CV_8UC1, const_cast<std::uint8_t*>(observation + 2 * plane)),
        cv::Mat(height_, width_, CV_8UC1, const_cast<std::uint8_t*>(observation + plane)),
        cv::Mat(height_, width_, CV_8UC1, const_cast<std::uint8_t*>(observation))};
    cv::merge(planes, bgr);
  }
  cv::Mat big;
  cv::resize(bgr, big, cv::Size(width_ * scale_, height_ * scale_), 0, 0, cv::INTER_NEAREST);
  if (big.cols != video_width_ || big.rows != video_height_) {  // an odd side: one black row or column more
    cv::copyMakeBorder(big, big, 0, video_height_ - big.rows, 0, video_width_ - big.cols, cv::BORDER_CONSTANT,
                       cv::Scalar::all(0));
  }
  file_.write(big);
}

}  // namespace ivrl::envs
