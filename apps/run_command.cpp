// `hlsfusion run`: KinectFusion over a dataset, writing trajectory, summary, mesh and pictures.
#include <cstdio>
#include <fstream>
#include <optional>
#include <nlohmann/json.hpp>

#include "auto_init.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "hlsfusion/pipeline.hpp"
#include "interrupt.hpp"
#include "io/trajectory_io.hpp"
#include "io/volume_file.hpp"
#include "run_report.hpp"
#include "source.hpp"

namespace hf::cli {

void add_run_command(CLI::App& app, RunOptions& o) {
  add_source_options(app, o.source);
  app.add_option("--frames", o.frames, "Frames to process (default: all)");
  app.add_option("--out", o.out, "Output directory")->capture_default_str();
  app.add_option("--ratio", o.ratio, "Compute size = input / ratio (1, 2, 4, 8; default 2)");
  app.add_option("--volume-resolution", o.volume_resolution, "Voxels per volume side (default 256)");
  app.add_option("--volume-size", o.volume_size, "Volume side in metres (default 8)");
  app.add_option("--init-pose", o.init_pose,
                 "Camera start X,Y,Z as fractions of the volume size (SLAMBench -p, default 0.5,0.5,0), or 'auto'");
  app.add_option("--tracking-rate", o.tracking_rate, "Track every Nth frame (default 1)");
  app.add_option("--integration-rate", o.integration_rate, "Integrate every Nth frame (default 1)");
  app.add_option("--mu", o.mu, "TSDF truncation distance in metres (default 0.1)");
  app.add_option("--schedule", o.schedule, "Kernel schedule for every kernel: ref, fast or hw")->capture_default_str();
  app.add_option("--hw", o.hw,
                 "Comma-separated kernels to run as C-simulated HLS on top of --schedule (e.g. bilateral_filter,track)");
  app.add_option("--config", o.config_file, "JSON config file (keys as in summary.json's config); flags override it");
  app.add_flag("--quiet", o.quiet, "No progress line");
  app.add_flag("--no-renders", o.no_renders, "Skip mesh.ply and the PNG pictures");
  app.add_option("--save-volume", o.save_volume, "Save the map (TSDF volume and last pose) to FILE at the end or on interrupt");
  app.add_option("--load-volume", o.load_volume,
                 "Continue mapping from a saved map: its volume, size and last camera pose (--init-pose is ignored)");
  app.add_option("--start-frame", o.start_frame, "First dataset frame to process (0-based, default 0)");
}

namespace {

/// defaults < config file < dataset's own (size, camera) < flags. run's defaults are Config's
/// but for the rates: it tracks and integrates every frame (SLAMBench's default tracking rate; at
/// the thesis's rate 2 the synthetic default's ATE is 2.3x worse), in real time on two cores.
Config build_config(const RunOptions& o, const CLI::App& sub, const io::DatasetInfo& info, bool& init_pose_given) {
  Config cfg;
  cfg.tracking_rate = cfg.integration_rate = 1;
  init_pose_given = false;
  if (!o.config_file.empty()) {
    load_config_file(o.config_file, cfg);
    std::ifstream in(o.config_file);
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    init_pose_given = j.is_object() && (j.contains("init_pose") || j.contains("init_pose_auto"));
  }
  apply_dataset(cfg, info);
  if (sub.count("--ratio")) cfg.compute_ratio = o.ratio;
  if (sub.count("--volume-resolution")) cfg.volume_resolution = o.volume_resolution;
  if (sub.count("--volume-size")) cfg.volume_size_m = o.volume_size;
  if (sub.count("--tracking-rate")) cfg.tracking_rate = o.tracking_rate;
  if (sub.count("--integration-rate")) cfg.integration_rate = o.integration_rate;
  if (sub.count("--mu")) cfg.mu_m = o.mu;
  if (!o.init_pose.empty()) {
    init_pose_given = true;
    if (o.init_pose == "auto") {
      cfg.init_pose_auto = true;
    } else {
      const auto v = parse_numbers(o.init_pose, 3, "--init-pose");
      cfg.init_pose = {v[0], v[1], v[2]};
      cfg.init_pose_auto = false;
    }
  }
  if (!init_pose_given && info.suggested_init_pose) cfg.init_pose = *info.suggested_init_pose;
  cfg.validate();
  return cfg;
}

}  // namespace

namespace {

/// Warns when the camera starts outside the volume: such a run integrates and tracks nothing
/// until the camera enters, which otherwise looks like a run that silently failed.
void warn_if_outside(const Pipeline& p) {
  if (p.camera_in_volume()) return;
  const Eigen::Vector3f c = p.pose().topRightCorner<3, 1>();
  std::fprintf(stderr,
               "warning: the camera starts at (%.2f, %.2f, %.2f) m, outside the volume [0, %.2f]^3 m: nothing is "
               "integrated or tracked until it enters it (check --init-pose, fractions of --volume-size, and "
               "--volume-size)\n",
               c.x(), c.y(), c.z(), p.config().volume_size_m);
}

}  // namespace

int run_command(const RunOptions& o, const CLI::App& sub) {
  install_interrupt_handlers();
  auto data = open_source(o.source);
  const io::DatasetInfo& info = data->info();
  bool init_pose_given = false;
  if (o.start_frame < 0) throw UsageError("--start-frame must be >= 0");
  if (static_cast<size_t>(o.start_frame) >= data->size())
    throw UsageError("--start-frame " + std::to_string(o.start_frame) + " is past the dataset's " +
                     std::to_string(data->size()) + " frames");
  const size_t start = static_cast<size_t>(o.start_frame);
  std::optional<io::SavedMap> map;
  if (!o.load_volume.empty()) map = io::read_volume_file(o.load_volume);
  Config cfg = build_config(o, sub, info, init_pose_given);
  if (map) {
    // The saved map fixes the volume unless the user asked for another (then load_map says so).
    if (!sub.count("--volume-resolution")) cfg.volume_resolution = map->volume.resolution;
    if (!sub.count("--volume-size")) cfg.volume_size_m = map->volume.size_m;
    if (!o.init_pose.empty()) std::fprintf(stderr, "warning: --init-pose is ignored with --load-volume (the map's pose is used)\n");
    cfg.init_pose_auto = false;
    cfg.validate();
  }
  const ScheduleTable schedules = schedule_table(o.schedule, o.hw);
  const size_t n = frames_to_process(o.frames, sub.count("--frames") > 0, data->size() - start);
  if (n == 0) throw InputError(info.path + ": the dataset has no frames");
  make_directory(o.out);

  if (cfg.init_pose_auto) {
    Eigen::Vector3f f;
    if (auto_init_fractions(data->frame(start), cfg, f)) cfg.init_pose = f;
    else std::fprintf(stderr, "warning: --init-pose auto: frame %zu has no depth, keeping %.2f,%.2f,%.2f\n", start,
                      cfg.init_pose.x(), cfg.init_pose.y(), cfg.init_pose.z());
  }
  Pipeline pipeline(cfg, schedules);
  if (map) {
    pipeline.load_map(std::move(map->volume), map->pose);
    map.reset();
  }
  warn_if_outside(pipeline);

  if (!o.quiet)
    std::fprintf(stderr, "hlsfusion run: %s (%s), %zu of %zu frames, %dx%d -> %dx%d, volume %d^3 over %.2f m, schedule %s%s%s\n",
                 info.path.c_str(), info.kind.c_str(), n, data->size(), cfg.input_width, cfg.input_height,
                 cfg.compute_width(), cfg.compute_height(), cfg.volume_resolution, cfg.volume_size_m, o.schedule.c_str(),
                 o.hw.empty() ? "" : ", hw: ", o.hw.c_str());

  RunStats stats;
  io::TumTrajectoryWriter trajectory(o.out + "/trajectory.tum");
  Progress progress(n, !o.quiet);
  std::string stopped_by;  // the error that ended the run early, if any
  for (size_t i = start; i < start + n && interrupt_signal() == 0; ++i) {
    // A frame that cannot be read (an undecodable or missing PNG, another size) is skipped:
    // one bad file in a recording must not cost the run; tracking counts it as lost and picks up
    // again at the next good frame near the last pose.
    DepthFrame frame;
    try {
      frame = data->frame(i);
      if (frame.depth.width != cfg.input_width || frame.depth.height != cfg.input_height)
        throw InputError("frame " + std::to_string(i) + " is " + std::to_string(frame.depth.width) + "x" +
                         std::to_string(frame.depth.height) + ", the sequence is " + std::to_string(cfg.input_width) +
                         "x" + std::to_string(cfg.input_height));
    } catch (const InputError& e) {
      std::fprintf(stderr, "warning: skipping frame %zu: %s\n", i, e.what());
      stats.add_skipped(i);
      continue;
    }
    FrameResult r;
    try {
      r = pipeline.process(frame);
      if (!r.pose.allFinite()) throw std::runtime_error("internal error: non-finite pose at frame " + std::to_string(i));
    } catch (const std::exception& e) {
      // The pipeline itself failed: stop, but keep what the frames before this one built.
      stopped_by = "frame " + std::to_string(i) + ": " + e.what();
      break;
    }
    stats.add(r, frame.timestamp_s, i);
    trajectory.append(stats.trajectory.back());
    char detail[160];
    std::snprintf(detail, sizeof detail, "tracked %zu  %.1f FPS", stats.tracked, stats.fps());
    progress.update(stats.frames + stats.skipped.size(), detail);
  }
  progress.finish();
  const int sig = interrupt_signal();
  if (sig != 0)
    std::fprintf(stderr, "hlsfusion run: interrupted after %zu frames; writing the outputs\n", stats.frames);

  if (!o.save_volume.empty()) io::write_volume_file(o.save_volume, pipeline.volume(), pipeline.pose());
  RunReport report = make_report(pipeline, stats, info, *data, o.hw.empty() ? o.schedule : o.schedule + " + hw " + o.hw,
                                o.no_renders, !o.quiet);
  report.summary["interrupted"] = sig != 0;
  if (sig != 0) report.summary["interrupt_signal"] = sig;
  report.summary["start_frame"] = start;
  if (!o.load_volume.empty()) report.summary["loaded_volume"] = o.load_volume;
  if (!stopped_by.empty()) report.summary["stopped_by_error"] = stopped_by;
  write_run_outputs(o.out, report, pipeline, stats, info, o.no_renders);
  print_run_summary(stdout, o.out, report);
  if (!stopped_by.empty()) throw std::runtime_error(stopped_by + " (outputs of the frames before it are in " + o.out + ")");
  return sig != 0 ? 128 + sig : 0;
}

}  // namespace hf::cli
