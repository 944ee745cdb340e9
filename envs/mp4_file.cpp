#include "envs/mp4_file.h"

#include <fmt/format.h>
#include <opencv2/videoio.hpp>

#include <cctype>
#include <filesystem>

#include "core/error.h"
#include "core/mp4_layout.h"
#include "core/text.h"

namespace ivrl::envs {

void check_mp4_name(const std::string& path, const std::string& flag) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".mp4") {
    throw UsageError(
        fmt::format("{} {}: the video is written as MP4; give a name ending in .mp4", flag, printable(path)));
  }
}

Mp4File::Mp4File(const std::string& path, double fps, int width, int height) : path_(path), file_(path) {
  // FFmpeg explicitly: no silent fall-through to other backends (and their warnings) on failure.
  // As a file: URL, so FFmpeg never reads a name like "run-10:00.mp4" or "pipe:1/v.mp4" as another protocol.
  const std::string url = "file:" + std::filesystem::absolute(file_.temp()).string();
  writer_ = std::make_unique<cv::VideoWriter>(url, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps,
                                              cv::Size(width, height), true);
  if (!writer_->isOpened()) {
    // The name ends in .mp4 already (check_mp4_name): FFmpeg's own reason, if any, is on stderr above.
    throw IoError(
        fmt::format("{}: FFmpeg cannot open it for writing an MP4 video ({} x {} frames); check the "
                    "folder, and that FFmpeg's MPEG-4 encoder is installed (libavcodec)",
                    printable(path), width, height));
  }
}

Mp4File::~Mp4File() = default;

void Mp4File::write(const cv::Mat& bgr) {
  writer_->write(bgr);
  ++frames_;
}

void Mp4File::finish() {
  writer_->release();
  const Mp4Layout layout = read_mp4_layout(file_.temp());
  if (!layout.complete) {
    throw IoError(fmt::format("{}: the video file was cut short while it was written (is the disk full or a file "
                              "size limit set?); nothing was left at the path",
                              path_),
                  kExitFailure);
  }
  if (!layout.samples) {
    throw IoError(fmt::format("{}: the video file has no sample table for the {} frames written (the encoder wrote "
                              "a movie without a track); nothing was left at the path",
                              path_, frames_),
                  kExitFailure);
  }
  if (*layout.samples != frames_) {
    throw IoError(fmt::format("{}: the video file holds {} of the {} frames written; nothing was left at the path",
                              path_, *layout.samples, frames_),
                  kExitFailure);
  }
  file_.commit();
}

}  // namespace ivrl::envs
