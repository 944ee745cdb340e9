#include "envs/video_writer.h"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <vector>

#include "core/error.h"

namespace ivrl::envs {

namespace {

// The video frame's side along `axis` (1 rows, 2 columns) of `spec`'s pixel observation drawn `scale` times
// larger, once the env is known to have pixels to record.
int scaled_side(const EnvSpec& spec, std::size_t axis, int scale) {
  if (spec.obs_type != ObsType::kPixels || spec.obs_shape.size() != 3) {
    throw EnvError(fmt::format("--video: env '{}' has no pixel observation to record", spec.name));
  }
  return spec.obs_shape[axis] * scale;
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, const EnvSpec& spec, double fps, int scale)
    : file_(path, fps, scaled_side(spec, 2, scale), scaled_side(spec, 1, scale)), scale_(scale) {
  channels_ = spec.obs_shape[0];
  height_ = spec.obs_shape[1];
  width_ = spec.obs_shape[2];
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::finish() {
  file_.finish();
}

void VideoWriter::write(const std::uint8_t* observation) {
  const std::size_t plane = static_cast<std::size_t>(height_) * static_cast<std::size_t>(width_);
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
  file_.write(big);
}

}  // namespace ivrl::envs
