// H.264 video from a stream of frames: raw RGBA piped into the ffmpeg binary, nothing buffered.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "engine/common/atomic_file.hpp"
#include "render/image.hpp"

namespace felis::render {

class PipedProcess;

struct VideoOptions {
  double fps = 30.0;                // frames per second of the output; default 30
  int crf = 20;                     // libx264 constant rate factor (lower = better); default 20
  std::string preset = "veryfast";  // libx264 speed/size preset; default "veryfast"
  std::string ffmpeg = "ffmpeg";    // executable, looked up on PATH; default "ffmpeg"
  int expected_frames = 0;          // total passed to `progress` (0 = unknown); default 0
  std::function<void(int frames_done, int frames_total)> progress;  // after each frame; optional
};

// Usage: VideoWriter video("walk.mp4", 640, 480); video.add_frame(img) ...; video.finish();
// ffmpeg writes to a temporary name beside `path`; finish() renames it into place only if ffmpeg
// succeeded. Destroying an unfinished writer kills ffmpeg and deletes the temporary file.
// Odd sizes are padded to even (yuv420p needs it). Errors: std::runtime_error with ffmpeg's log.
class VideoWriter {
 public:
  VideoWriter(std::string path, int width, int height, VideoOptions options = {});
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Sends one frame (top-down rows, the writer's width x height).
  void add_frame(const Image& frame);
  // Ends the stream, waits for ffmpeg and moves the file into place.
  void finish();

  int frames_written() const { return frames_written_; }
  const std::string& path() const { return path_; }

 private:
  void abort_output();

  std::string path_;
  std::unique_ptr<PendingFile> output_;  // ffmpeg's temporary output, renamed by finish()
  int width_;
  int height_;
  VideoOptions options_;
  std::unique_ptr<PipedProcess> ffmpeg_;
  int frames_written_ = 0;
};

}  // namespace felis::render
