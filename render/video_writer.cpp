#include "render/video_writer.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "engine/common/atomic_file.hpp"
#include "engine/common/number_text.hpp"
#include "render/subprocess.hpp"

namespace felis::render {

VideoWriter::VideoWriter(std::string path, int width, int height, VideoOptions options)
    : path_(std::move(path)), width_(width), height_(height), options_(std::move(options)) {
  if (width_ <= 0 || height_ <= 0) {
    throw std::invalid_argument("VideoWriter " + path_ + ": frame size must be positive");
  }
  if (!(options_.fps > 0.0)) {
    throw std::invalid_argument("VideoWriter " + path_ + ": fps must be positive");
  }
  output_ = std::make_unique<PendingFile>(path_);
  const std::vector<std::string> command = {
      options_.ffmpeg,
      "-hide_banner",
      "-loglevel",
      "error",
      "-nostdin",
      "-y",
      "-f",
      "rawvideo",
      "-pix_fmt",
      "rgba",
      "-s",
      std::to_string(width_) + "x" + std::to_string(height_),
      "-r",
      number_text(options_.fps),
      "-i",
      "-",
      "-vf",
      "pad=ceil(iw/2)*2:ceil(ih/2)*2",  // rows arrive top-down: no vflip needed
      "-c:v",
      "libx264",
      "-preset",
      options_.preset,
      "-crf",
      std::to_string(options_.crf),
      "-pix_fmt",
      "yuv420p",
      output_->temporary().string()};
  try {
    ffmpeg_ = std::make_unique<PipedProcess>(command);
    output_->set_writer(ffmpeg_->pid());
  } catch (const std::exception& e) {
    throw std::runtime_error("VideoWriter " + path_ + ": " + e.what());
  }
}

VideoWriter::~VideoWriter() {
  if (ffmpeg_) abort_output();
}

void VideoWriter::abort_output() {
  ffmpeg_.reset();  // kills ffmpeg if it is still running
  output_.reset();  // removes the temporary file
}

void VideoWriter::add_frame(const Image& frame) {
  if (!ffmpeg_) throw std::logic_error("VideoWriter " + path_ + ": add_frame after finish");
  if (frame.width != width_ || frame.height != height_ ||
      frame.rgba.size() != frame.offset(0, frame.height)) {
    throw std::invalid_argument("VideoWriter " + path_ + ": frame is " +
                                std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                ", expected " + std::to_string(width_) + "x" +
                                std::to_string(height_));
  }
  if (!ffmpeg_->write_all(frame.rgba.data(), frame.rgba.size())) {
    const ProcessResult result = ffmpeg_->close_and_wait();
    abort_output();
    throw std::runtime_error("VideoWriter " + path_ + ": ffmpeg stopped reading after " +
                             std::to_string(frames_written_) + " frames (exit " +
                             std::to_string(result.exit_status) + "): " + result.error_output);
  }
  ++frames_written_;
  if (options_.progress) options_.progress(frames_written_, options_.expected_frames);
}

void VideoWriter::finish() {
  if (!ffmpeg_) throw std::logic_error("VideoWriter " + path_ + ": finish called twice");
  const ProcessResult result = ffmpeg_->close_and_wait();
  if (result.exit_status != 0 || frames_written_ == 0) {
    abort_output();
    throw std::runtime_error("VideoWriter " + path_ + ": ffmpeg failed (exit " +
                             std::to_string(result.exit_status) + ", " +
                             std::to_string(frames_written_) + " frames): " + result.error_output);
  }
  ffmpeg_.reset();
  output_->commit();
  output_.reset();
}

}  // namespace felis::render
