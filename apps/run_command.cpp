// `hlsfusion run`: KinectFusion over a dataset, writing trajectory, summary, mesh and pictures.
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "auto_init.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "hlsfusion/pipeline.hpp"
#include "io/trajectory_io.hpp"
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
  app.add_option("--tracking-rate", o.tracking_rate, "Track every Nth frame (default 2)");
  app.add_option("--integration-rate", o.integration_rate, "Integrate every Nth frame (default 2)");
  app.add_option("--mu", o.mu, "TSDF truncation distance in metres (default 0.1)");
  app.add_option("--schedule", o.schedule, "Kernel schedule for every kernel: ref, fast or hw")->capture_default_str();
  app.add_option("--hw", o.hw,
                 "Comma-separated kernels to run as C-simulated HLS on top of --schedule (e.g. bilateral_filter,track)");
  app.add_option("--config", o.config_file, "JSON config file (keys as in summary.json's config); flags override it");
  app.add_flag("--quiet", o.quiet, "No progress line");
  app.add_flag("--no-renders", o.no_renders, "Skip mesh.ply and the PNG pictures");
}

namespace {

/// defaults < config file < dataset's own (size, camera) < flags.
Config build_config(const RunOptions& o, const CLI::App& sub, const io::DatasetInfo& info, bool& init_pose_given) {
  Config cfg;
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

int run_command(const RunOptions& o, const CLI::App& sub) {
  auto data = open_source(o.source);
  const io::DatasetInfo& info = data->info();
  bool init_pose_given = false;
  Config cfg = build_config(o, sub, info, init_pose_given);
  const ScheduleTable schedules = schedule_table(o.schedule, o.hw);
  const size_t n = frames_to_process(o.frames, sub.count("--frames") > 0, data->size());
  if (n == 0) throw InputError(info.path + ": the dataset has no frames");
  make_directory(o.out);

  DepthFrame first = data->frame(0);
  if (cfg.init_pose_auto) {
    Eigen::Vector3f f;
    if (auto_init_fractions(first, cfg, f)) cfg.init_pose = f;
    else std::fprintf(stderr, "warning: --init-pose auto: frame 0 has no depth, keeping %.2f,%.2f,%.2f\n",
                      cfg.init_pose.x(), cfg.init_pose.y(), cfg.init_pose.z());
  }
  Pipeline pipeline(cfg, schedules);

  if (!o.quiet)
    std::fprintf(stderr, "hlsfusion run: %s (%s), %zu of %zu frames, %dx%d -> %dx%d, volume %d^3 over %.2f m, schedule %s%s%s\n",
                 info.path.c_str(), info.kind.c_str(), n, data->size(), cfg.input_width, cfg.input_height,
                 cfg.compute_width(), cfg.compute_height(), cfg.volume_resolution, cfg.volume_size_m, o.schedule.c_str(),
                 o.hw.empty() ? "" : ", hw: ", o.hw.c_str());

  RunStats stats;
  Progress progress(n, !o.quiet);
  for (size_t i = 0; i < n; ++i) {
    const DepthFrame frame = i == 0 ? std::move(first) : data->frame(i);
    const FrameResult r = pipeline.process(frame);
    if (!r.pose.allFinite()) throw std::runtime_error("internal error: non-finite pose at frame " + std::to_string(i));
    stats.add(r, frame.timestamp_s);
    char detail[160];
    std::snprintf(detail, sizeof detail, "tracked %zu  %.1f FPS", stats.tracked, stats.fps());
    progress.update(i + 1, detail);
  }
  progress.finish();

  RunReport report = make_report(pipeline, stats, info, *data, o.hw.empty() ? o.schedule : o.schedule + " + hw " + o.hw,
                                o.no_renders, !o.quiet);
  write_run_outputs(o.out, report, pipeline, stats, info, o.no_renders);
  print_run_summary(stdout, o.out, report);
  return 0;
}

}  // namespace hf::cli
