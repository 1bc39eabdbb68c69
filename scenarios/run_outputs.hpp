// The pictures of one `felis run`: the video and snapshot strip captured while the episode runs
// (RunRenderer), and the gnuplot figures made from its timeseries.csv afterwards
// (write_run_plots). See docs/figures.md.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/body/body_state.hpp"
#include "engine/sim/episode.hpp"
#include "render/camera.hpp"
#include "render/image.hpp"
#include "scenarios/scenario_spec.hpp"

namespace felis::render {
class SceneRenderer;
class VideoWriter;
}  // namespace felis::render

namespace felis::scenarios {

// The camera an OutputSpec asks for (`camera`, `width`, `height`).
render::CameraSpec camera_for(const OutputSpec& output);

// Times (s) of the snapshot strip's frames for a run of `duration` s: `count` frames at even
// intervals from the start to the end, t_i = i * duration / (count - 1); one frame: duration / 2.
std::vector<double> snapshot_times(double duration, int count);

// Frames in a real-time video of `duration` s at `fps`: round(duration * fps).
int video_frame_count(double duration, double fps);

// Captures the frames of one run. Construct it only when the run renders (snapshots or video on
// and not --no-render): constructing it starts the OSMesa context and, for a video, ffmpeg.
// Usage:
//   RunRenderer pictures(spec.output, out_dir, spec.episode.duration, spec.episode.world.timestep);
//   run_episode(spec.episode, controller, pictures.observer());
//   pictures.finish();   // video.mp4 renamed into place, snapshots.png written
// If the run fails before finish(), the destructor kills ffmpeg and leaves no file behind.
class RunRenderer {
 public:
  // out_dir: the run's folder (created). duration, timestep: s, of the planned episode.
  // show_progress: print "video: frames done/total" on stderr when stderr is a terminal.
  RunRenderer(const OutputSpec& output, std::filesystem::path out_dir, double duration,
              double timestep, bool show_progress = true);
  ~RunRenderer();
  RunRenderer(const RunRenderer&) = delete;
  RunRenderer& operator=(const RunRenderer&) = delete;

  // The episode observer: calls capture(body.state(), body.sensors().time) when a frame is due
  // (valid while this RunRenderer lives).
  sim::StepObserver observer();

  // Offers the state at `time` (s): renders it into the video when the next frame (k / fps) is
  // due, and keeps it when the next snapshot is due. A frame is due from half a timestep before
  // its time. Call with increasing times.
  void capture(const body::BodyState& state, double time);
  // True when capture() would use a state at `time` (cheap: lets the observer skip state()).
  bool frame_due(double time) const;

  // Ends the video (ffmpeg finishes, the file is renamed into place) and writes the snapshot
  // strip. Returns the files written. Throws std::runtime_error on an ffmpeg or PNG failure.
  std::vector<std::filesystem::path> finish();

  int video_frames_written() const;
  int video_frames_expected() const { return video_frames_expected_; }
  // s, the times of the states kept for the strip so far (its frame labels).
  const std::vector<double>& snapshot_times_taken() const { return snapshot_taken_at_; }

 private:
  const render::Image& render_once(const body::BodyState& state, double time);

  OutputSpec output_;
  std::filesystem::path out_dir_;
  double half_step_;
  bool show_progress_;
  std::unique_ptr<render::SceneRenderer> renderer_;
  std::unique_ptr<render::VideoWriter> video_;
  int video_frames_expected_ = 0;
  int next_video_frame_ = 0;
  std::vector<double> snapshot_times_;
  std::vector<render::Image> snapshot_frames_;
  std::vector<double> snapshot_taken_at_;
  const render::Image* last_frame_ = nullptr;  // the renderer's latest image
  double last_render_time_ = -1.0;             // s, the time last_frame_ shows
};

// Which figures a run's outputs produced and which were left out (with the reason).
struct PlotReport {
  std::vector<std::filesystem::path> written;  // the PNGs (each with its .gp beside it)
  std::vector<std::string> skipped;            // "pf.png: no column 'LF_pf1' in ..."
};

// The first of `columns` absent from `available` (a CSV's header), or "" when all are present.
std::string first_missing_column(const std::vector<std::string>& available,
                                 const std::vector<std::string>& columns);

// The gnuplot figures of one run folder, chosen by what its files contain:
//   torso.png (Fig. 7: t, torso_ax, torso_vx), torque.png (Fig. 8: the 12 <leg>_<joint>_torque),
//   pf.png (Fig. 5: <leg>_pf1, <leg>_pf2), gait.png (footfalls: <leg>_stance) from `csv`;
//   muscle_curves.png from force_length.csv / force_velocity.csv in out_dir (the muscle bench).
// A figure whose columns are absent is skipped (listed in `skipped`); a gnuplot failure throws.
// `columns`: the CSV's header when it is in memory (sim::Recording::columns()); empty: read from
// the file.
PlotReport write_run_plots(const std::filesystem::path& csv, const std::filesystem::path& out_dir,
                           const std::vector<std::string>& columns = {});

}  // namespace felis::scenarios
