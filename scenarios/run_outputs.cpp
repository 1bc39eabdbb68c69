#include "scenarios/run_outputs.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "engine/common/csv.hpp"
#include "engine/sim/timeseries_columns.hpp"
#include "render/csv_header.hpp"
#include "render/plots.hpp"
#include "render/png_writer.hpp"
#include "render/scene_renderer.hpp"
#include "render/snapshot_strip.hpp"
#include "render/video_writer.hpp"

namespace felis::scenarios {

namespace fs = std::filesystem;

render::CameraSpec camera_for(const OutputSpec& output) {
  render::CameraSpec camera;
  if (output.camera == "front") camera.view = render::CameraSpec::View::front;
  if (output.camera == "oblique") camera.view = render::CameraSpec::View::oblique;
  camera.width = output.width;
  camera.height = output.height;
  return camera;
}

std::vector<double> snapshot_times(double duration, int count) {
  if (count <= 0) return {};
  if (count == 1) return {0.5 * duration};
  std::vector<double> times(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) times[i] = duration * i / (count - 1);
  return times;
}

int video_frame_count(double duration, double fps) {
  return static_cast<int>(std::lround(duration * fps));
}

RunRenderer::RunRenderer(const OutputSpec& output, fs::path out_dir, double duration,
                         double timestep, bool show_progress)
    : output_(output),
      out_dir_(std::move(out_dir)),
      half_step_(0.5 * timestep),
      show_progress_(show_progress && isatty(STDERR_FILENO)) {
  fs::create_directories(out_dir_);
  renderer_ = std::make_unique<render::SceneRenderer>(camera_for(output_));
  if (output_.snapshots) snapshot_times_ = snapshot_times(duration, output_.snapshot_count);
  if (output_.video) {
    video_frames_expected_ = video_frame_count(duration, output_.video_fps);
    render::VideoOptions options;
    options.fps = output_.video_fps;
    options.expected_frames = video_frames_expected_;
    if (show_progress_) {
      options.progress = [](int done, int total) {
        std::fprintf(stderr, "\rvideo: %d/%d frames", done, total);
        if (done == total) std::fputc('\n', stderr);
      };
    }
    video_ = std::make_unique<render::VideoWriter>((out_dir_ / "video.mp4").string(), output_.width,
                                                   output_.height, options);
  }
}

RunRenderer::~RunRenderer() = default;

sim::StepObserver RunRenderer::observer() {
  return [this](const body::CatBody& body) {
    const double time = body.sensors().time;
    if (frame_due(time)) capture(body.state(), time);
  };
}

bool RunRenderer::frame_due(double time) const {
  const bool video_due = video_ && next_video_frame_ < video_frames_expected_ &&
                         time >= next_video_frame_ / output_.video_fps - half_step_;
  const std::size_t next_snapshot = snapshot_frames_.size();
  const bool snapshot_due =
      next_snapshot < snapshot_times_.size() && time >= snapshot_times_[next_snapshot] - half_step_;
  return video_due || snapshot_due;
}

const render::Image& RunRenderer::render_once(const body::BodyState& state, double time) {
  // The renderer's image stays valid until the next render(), so a video frame and a snapshot
  // due at the same step share one rendering.
  if (last_frame_ == nullptr || time != last_render_time_) {
    last_frame_ = &renderer_->render(state);
    last_render_time_ = time;
  }
  return *last_frame_;
}

void RunRenderer::capture(const body::BodyState& state, double time) {
  while (video_ && next_video_frame_ < video_frames_expected_ &&
         time >= next_video_frame_ / output_.video_fps - half_step_) {
    // Normally one frame per due step; if the steps are coarser than 1/fps, a state is repeated
    // so that the video keeps its real-time length.
    video_->add_frame(render_once(state, time));
    ++next_video_frame_;
  }
  while (snapshot_frames_.size() < snapshot_times_.size() &&
         time >= snapshot_times_[snapshot_frames_.size()] - half_step_) {
    snapshot_frames_.push_back(render_once(state, time));
    snapshot_taken_at_.push_back(time);
  }
}

std::vector<fs::path> RunRenderer::finish() {
  std::vector<fs::path> written;
  if (video_) {
    video_->finish();
    written.push_back(video_->path());
    video_.reset();
  }
  if (output_.snapshots && !snapshot_frames_.empty()) {
    render::SnapshotStripSpec strip;
    strip.rows = std::min(output_.snapshot_rows, static_cast<int>(snapshot_frames_.size()));
    strip.downsample = output_.snapshot_downsample;
    strip.label_scale = output_.snapshot_downsample > 1 ? 2 : 3;
    const fs::path path = out_dir_ / "snapshots.png";
    render::write_png(render::compose_snapshot_strip(snapshot_frames_, snapshot_taken_at_, strip),
                      path.string());
    written.push_back(path);
  }
  return written;
}

int RunRenderer::video_frames_written() const {
  return video_ ? video_->frames_written() : next_video_frame_;
}

std::string first_missing_column(const std::vector<std::string>& available,
                                 const std::vector<std::string>& columns) {
  for (const std::string& column : columns)
    if (std::find(available.begin(), available.end(), column) == available.end()) return column;
  return {};
}

PlotReport write_run_plots(const fs::path& csv, const fs::path& out_dir,
                           const std::vector<std::string>& columns) {
  struct Figure {
    const char* name;
    std::vector<std::string> columns;
    render::PlotFiles (*plot)(const std::vector<render::PlotRun>&, const std::string&,
                              const render::PlotStyle&);
  };
  const std::vector<Figure> figures = {
      {"torso.png", {"t", "torso_ax", "torso_vx"}, &render::plot_torso},
      {"torque.png", sim::columns::per_joint("torque"), &render::plot_torque},
      {"pf.png", sim::columns::per_leg({"pf1", "pf2"}), &render::plot_pf},
      {"gait.png", sim::columns::per_leg({"stance"}), &render::plot_gait},
  };
  PlotReport report;
  const bool has_csv = fs::exists(csv);
  const std::vector<std::string> header =
      !columns.empty() || !has_csv ? columns : CsvTable::read_header(csv);
  const std::vector<render::PlotRun> runs = {{csv.string(), "", header}};
  for (const Figure& figure : figures) {
    if (!has_csv) {
      report.skipped.push_back(std::string(figure.name) + ": no " + csv.string());
      continue;
    }
    std::string missing = first_missing_column(header, {"t"});
    if (missing.empty()) missing = first_missing_column(header, figure.columns);
    if (!missing.empty()) {
      report.skipped.push_back(std::string(figure.name) + ": no column '" + missing + "' in " +
                               csv.string());
      continue;
    }
    const fs::path png = out_dir / figure.name;
    figure.plot(runs, png.string(), render::PlotStyle{});
    report.written.push_back(png);
  }
  const fs::path force_length = out_dir / "force_length.csv";
  const fs::path force_velocity = out_dir / "force_velocity.csv";
  const bool has_length = fs::exists(force_length), has_velocity = fs::exists(force_velocity);
  if (has_length || has_velocity) {
    std::vector<render::PlotRun> length_runs, velocity_runs;
    if (has_length) length_runs.push_back({force_length.string(), "muscle"});
    if (has_velocity) velocity_runs.push_back({force_velocity.string(), "muscle"});
    const fs::path png = out_dir / "muscle_curves.png";
    render::plot_muscle_curves(length_runs, velocity_runs, png.string());
    report.written.push_back(png);
  }
  return report;
}

}  // namespace felis::scenarios
