#include "envs/agent_video.h"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>

#include "core/error.h"
#include "envs/mp4_file.h"

namespace ivrl::envs {

namespace {

constexpr int kViewHeight = 336;  // the view is scaled up to at least this many rows

const cv::Scalar kText(235, 235, 235);
const cv::Scalar kDim(150, 150, 150);
const cv::Scalar kBar(80, 180, 255);
const cv::Scalar kBackground(30, 30, 30);

void text(cv::Mat& image, const std::string& s, int x, int y, const cv::Scalar& color, double size = 0.45) {
  cv::putText(image, s, cv::Point(x, y), cv::FONT_HERSHEY_SIMPLEX, size, color, 1, cv::LINE_AA);
}

}  // namespace

AgentVideoWriter::AgentVideoWriter(const std::string& path, const EnvSpec& spec, int frame_channels, double fps)
    : utility_names_(spec.utility_names()), frame_channels_(frame_channels) {
  if (spec.obs_type != ObsType::kPixels || spec.obs_shape.size() != 3) {
    throw EnvError(fmt::format("--video: env '{}' has no pixel observation to record", spec.name));
  }
  channels_ = spec.obs_shape[0];
  height_ = spec.obs_shape[1];
  width_ = spec.obs_shape[2];
  if ((frame_channels_ != 1 && frame_channels_ != 3) || channels_ % frame_channels_ != 0) {
    throw EnvError(fmt::format("--video: {} channels do not split into frames of {}", channels_, frame_channels_));
  }
  const int scale = std::max(1, (kViewHeight + height_ - 1) / height_);
  view_height_ = height_ * scale;
  view_width_ = width_ * scale;
  view_height_ += view_height_ % 2;  // even sizes for the encoder
  view_width_ += view_width_ % 2;
  // The panel's last line (the action) is 152 + 38 K rows down for K utilities: the frame grows to hold it.
  const int panel_height = 162 + 38 * static_cast<int>(utility_names_.size());
  frame_height_ = std::max(view_height_, panel_height + panel_height % 2);
  if (static_cast<long long>(width_) * scale + kPanelWidth > kMaxMp4Side) {  // a wide, flat observation
    throw EnvError(
        fmt::format("--video: a frame of {} x {} pixels drawn {}x beside the panel is wider than the {} "
                    "pixels an MPEG-4 video holds; record a smaller observation (env.frames.width, height)",
                    width_, height_, scale, kMaxMp4Side));
  }
  file_ = std::make_unique<Mp4File>(path, fps, width(), height());
}

AgentVideoWriter::~AgentVideoWriter() = default;

void AgentVideoWriter::finish() {
  file_->finish();
}

void AgentVideoWriter::write(const std::uint8_t* observation, const AgentPanel& panel) {
  const std::size_t plane = static_cast<std::size_t>(height_) * static_cast<std::size_t>(width_);
  const std::uint8_t* newest = observation + static_cast<std::size_t>(channels_ - frame_channels_) * plane;
  cv::Mat bgr;
  if (frame_channels_ == 1) {
    cv::cvtColor(cv::Mat(height_, width_, CV_8UC1, const_cast<std::uint8_t*>(newest)), bgr, cv::COLOR_GRAY2BGR);
  } else {
    std::vector<cv::Mat> planes = {cv::Mat(height_, width_, CV_8UC1, const_cast<std::uint8_t*>(newest + 2 * plane)),
                                   cv::Mat(height_, width_, CV_8UC1, const_cast<std::uint8_t*>(newest + plane)),
                                   cv::Mat(height_, width_, CV_8UC1, const_cast<std::uint8_t*>(newest))};
    cv::merge(planes, bgr);
  }
  cv::Mat frame(height(), width(), CV_8UC3, kBackground);
  cv::Mat view = frame(cv::Rect(0, 0, view_width_, view_height_));
  cv::resize(bgr, view, view.size(), 0, 0, cv::INTER_NEAREST);

  const int x = view_width_ + 12;
  int y = 22;
  text(frame, fmt::format("episode {}  step {}", panel.episode, panel.step), x, y, kText);
  y += 22;
  text(frame, fmt::format("score {:.2f}", panel.score), x, y, kText, 0.6);
  y += 26;
  text(frame, "needs weights", x, y, kDim);
  y += 8;
  const int bar_width = kPanelWidth - 130;
  for (std::size_t k = 0; k < utility_names_.size(); ++k) {
    const float w = k < panel.weights.size() ? std::clamp(panel.weights[k], 0.F, 1.F) : 0.F;
    y += 20;
    text(frame, utility_names_[k], x, y, kText, 0.4);
    const int bx = x + 80;
    cv::rectangle(frame, cv::Rect(bx, y - 11, bar_width, 12), kDim, 1);
    cv::rectangle(frame, cv::Rect(bx, y - 11, static_cast<int>(w * static_cast<float>(bar_width)), 12), kBar,
                  cv::FILLED);
    text(frame, fmt::format("{:.2f}", w), bx + bar_width + 4, y, kText, 0.4);
  }
  y += 28;
  text(frame, "utilities (last step)", x, y, kDim);
  for (std::size_t k = 0; k < utility_names_.size(); ++k) {
    y += 18;
    const float u = k < panel.utilities.size() ? panel.utilities[k] : 0.F;
    text(frame, fmt::format("{:<10} {:+.3f}", utility_names_[k], u), x, y, kText, 0.4);
  }
  y += 28;
  text(frame, "action", x, y, kDim);
  y += 18;
  text(frame, panel.action.substr(0, 34), x, y, kText, 0.4);
  file_->write(frame);
}

}  // namespace ivrl::envs
