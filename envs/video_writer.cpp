#include "envs/video_writer.h"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <vector>

#include "core/error.h"

namespace ivrl::envs {

namespace {

// The staged file of a video at `path`, once the env is known to have pixels to record.
std::string checked_video_path(const std::string& path, const EnvSpec& spec) {
  if (spec.obs_type != ObsType::kPixels || spec.obs_shape.size() != 3) {
    throw EnvError(fmt::format("--video: env '{}' has no pixel observation to record", spec.name));
  }
  const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
  if (!std::filesystem::is_directory(parent)) {
    throw IoError(fmt::format("{}: cannot write the video: directory {} does not exist", path, parent.string()));
  }
  return path;
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, const EnvSpec& spec, double fps, int scale)
    : file_(checked_video_path(path, spec)), scale_(scale) {
  channels_ = spec.obs_shape[0];
  height_ = spec.obs_shape[1];
  width_ = spec.obs_shape[2];
  // FFmpeg explicitly: no silent fall-through to other backends (and their warnings) on failure.
  writer_ = std::make_unique<cv::VideoWriter>(file_.temp(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'),
                                              fps, cv::Size(width_ * scale_, height_ * scale_), true);
  if (!writer_->isOpened()) {
    throw IoError(fmt::format("{}: cannot open for writing an MP4 video; give a name ending in .mp4", path));
  }
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::finish() {
  writer_->release();
  file_.commit();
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
  writer_->write(big);
  ++frames_;
}

}  // namespace ivrl::envs
