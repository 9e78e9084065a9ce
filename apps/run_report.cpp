#include "run_report.hpp"

#include <cmath>
#include <fstream>

#include "cli_common.hpp"
#include "io/atomic_file.hpp"
#include "io/outputs.hpp"
#include "io/png.hpp"
#include "io/synthetic/synthetic.hpp"
#include "io/trajectory_io.hpp"

namespace hf::cli {

void RunStats::add(const FrameResult& r, double timestamp_s, size_t index) {
  ++frames;
  if (r.track.ran && !r.track.ok) lost.push_back(index);
  tracked += r.track.ok ? 1 : 0;
  integrated += r.integrate.ran ? 1 : 0;
  pipeline_ms += r.total_ms;
  for (int k = 0; k < kKernelCount; ++k) kernel_ms_sum[k] += r.kernel_ms[k];
  trajectory.push_back({timestamp_s, r.pose.cast<double>()});
}

RunReport make_report(const Pipeline& p, const RunStats& s, const io::DatasetInfo& info, io::Dataset& data,
                      const std::string& schedule, bool skip_mesh, bool verbose) {
  RunReport r;
  nlohmann::json& j = r.summary;
  j["dataset"] = {{"kind", info.kind}, {"path", info.path}};
  j["frames"] = s.frames;
  j["tracked_frames"] = s.tracked;
  j["integrated_frames"] = s.integrated;
  j["lost_frames"] = s.lost.size() + s.skipped.size();
  j["lost_frame_indices"] = s.lost;
  j["skipped_frames"] = s.skipped.size();
  j["skipped_frame_indices"] = s.skipped;
  j["interrupted"] = false;
  j["fps"] = s.fps();
  j["mean_frame_ms"] = s.frames ? s.pipeline_ms / s.frames : 0.0;
  nlohmann::json kms = nlohmann::json::object(), sched = nlohmann::json::object();
  for (int k = 0; k < kKernelCount; ++k) {
    const Kernel kk = static_cast<Kernel>(k);
    kms[kernel_name(kk)] = s.frames ? s.kernel_ms_sum[k] / s.frames : 0.0;
    sched[kernel_name(kk)] = schedule_name(p.schedules()[kk]);
  }
  j["kernel_ms"] = kms;
  j["schedule"] = sched;
  j["config"] = p.config();
  j["schedule_requested"] = schedule;

  if (!info.ground_truth.empty()) {
    if (eval::associate(s.trajectory, info.ground_truth).size() >= 3) {
      r.ate = eval::ate(s.trajectory, info.ground_truth);
      r.rpe = eval::rpe(s.trajectory, info.ground_truth);
      j["ate_rmse_m"] = r.ate->rmse_m;
      j["ate_mean_m"] = r.ate->mean_m;
      j["ate_median_m"] = r.ate->median_m;
      j["ate_max_m"] = r.ate->max_m;
      j["ate_matched_poses"] = r.ate->matched;
      j["rpe_trans_m"] = r.rpe->trans_rmse_m;
      j["rpe_rot_deg"] = r.rpe->rot_rmse_deg;
      // For plots in the estimate's (volume) frame: ground truth through the inverse alignment.
      const Eigen::Matrix4d inv = r.ate->alignment.inverse();
      for (const TimedPose& g : info.ground_truth) r.gt_in_volume.push_back({g.timestamp_s, inv * g.pose});
    } else if (verbose) {
      std::fprintf(stderr, "warning: fewer than 3 poses match the ground truth by timestamp; no ATE\n");
    }
  }
  if (!skip_mesh) {
    r.mesh = eval::marching_cubes(p.volume());
    j["mesh_vertices"] = r.mesh.vertices.size();
    j["mesh_triangles"] = r.mesh.triangles.size();
  }
  auto* synthetic = dynamic_cast<io::SyntheticDataset*>(&data);
  if (synthetic && !skip_mesh && !s.trajectory.empty()) {
    // The volume frame is tied to the scene by the first frame: its pose is the initial pose in
    // the volume and the ground truth's first pose in the scene (no fitting involved).
    const Eigen::Matrix4d volume_to_scene = info.ground_truth.front().pose * p.initial_pose().cast<double>().inverse();
    const eval::Mesh in_scene = eval::transformed(r.mesh, volume_to_scene);
    const io::SyntheticScene& scene = synthetic->scene();
    r.recon = eval::reconstruction_error(
        in_scene, [&](const Eigen::Vector3f& q) { return scene.sdf(q); }, scene.sample_surface(100000));
    j["recon_mean_abs_m"] = r.recon->mean_abs_sdf_m;
    j["recon_p95_abs_m"] = r.recon->p95_abs_sdf_m;
    j["recon_completeness"] = r.recon->completeness;
    j["recon_completeness_threshold_m"] = r.recon->threshold_m;
  }
  return r;
}

BirdseyeView birdseye_view(float volume_size_m, double min_camera_y, int size_px) {
  const float vs = volume_size_m;
  const float cut_y = static_cast<float>(min_camera_y) - 0.1f;
  const float distance = 4.0f * vs;
  BirdseyeView v;
  v.pose = Pose::Identity();
  // camera x = world x, camera y = world -z, camera z = world +y
  v.pose.block<3, 1>(0, 0) = Eigen::Vector3f(1, 0, 0);
  v.pose.block<3, 1>(0, 1) = Eigen::Vector3f(0, 0, -1);
  v.pose.block<3, 1>(0, 2) = Eigen::Vector3f(0, 1, 0);
  v.pose.block<3, 1>(0, 3) = Eigen::Vector3f(0.5f * vs, cut_y - distance, 0.5f * vs);
  const float f = 0.5f * size_px * (distance + 1.5f) / (0.5f * vs);
  v.K = Intrinsics{f, f, 0.5f * (size_px - 1), 0.5f * (size_px - 1)};
  v.near_m = distance;
  v.far_m = distance + vs;
  return v;
}

namespace {

/// The floor plan of a run: cut below its highest camera position (smallest y, +y is down).
void render_birdseye(const Pipeline& p, const Trajectory& traj, Image<Vec3f>& vertex, Image<Vec3f>& normal,
                     Eigen::Vector3f& eye, int size_px) {
  const float vs = p.config().volume_size_m;
  double min_y = vs;
  for (const auto& tp : traj) min_y = std::min(min_y, tp.pose(1, 3));
  const BirdseyeView v = birdseye_view(vs, min_y, size_px);
  eye = v.pose.topRightCorner<3, 1>();
  p.render_model(vertex, normal, v.pose, v.K, size_px, size_px, v.near_m, v.far_m);
}

}  // namespace

void write_run_outputs(const std::string& dir, const RunReport& r, const Pipeline& p, const RunStats& s,
                       const io::DatasetInfo& info, bool no_renders) {
  auto png = [&](const std::string& name, const Image<io::Rgb8>& img) {
    io::write_atomically(dir + "/" + name, [&](const std::string& tmp) { io::write_png_rgb8(tmp, img); });
  };
  // The dataset's ground truth beside the estimate, on the same clock, for `hlsfusion eval`.
  if (!info.ground_truth.empty())
    io::write_atomically(dir + "/groundtruth.tum",
                         [&](const std::string& tmp) { io::write_tum_trajectory(tmp, info.ground_truth); });
  if (!no_renders) {
    io::write_atomically(dir + "/mesh.ply", [&](const std::string& tmp) { io::write_ply(tmp, r.mesh); });

    const Config& c = p.config();
    Image<Vec3f> vertex, normal;
    p.render_model(vertex, normal, p.pose(), c.camera, c.input_width, c.input_height, c.near_plane_m, c.far_plane_m);
    const Eigen::Vector3f eye = p.pose().topRightCorner<3, 1>();
    png("render_final.png", io::shade(vertex, normal, eye));

    Eigen::Vector3f top_eye;
    render_birdseye(p, s.trajectory, vertex, normal, top_eye, 800);
    png("render_birdseye.png", io::shade(vertex, normal, top_eye));

    png("trajectory_top.png", io::plot_trajectories_top(s.trajectory, r.gt_in_volume));
  }
  // Last: a summary.json under its final name means every other output is complete.
  io::write_atomically(dir + "/summary.json", [&](const std::string& tmp) { write_json(tmp, r.summary); });
}

void print_run_summary(FILE* f, const std::string& dir, const RunReport& r) {
  const auto& j = r.summary;
  std::fprintf(f, "\nhlsfusion run summary\n");
  std::fprintf(f, "  frames            %d (tracked %d, integrated %d)\n", j["frames"].get<int>(),
               j["tracked_frames"].get<int>(), j["integrated_frames"].get<int>());
  if (j.value("interrupted", false)) std::fprintf(f, "  interrupted       by signal %d: outputs cover the frames processed\n", j.value("interrupt_signal", 0));
  if (j.value("lost_frames", 0) > 0)
    std::fprintf(f, "  lost              %d frames (%d skipped unread)\n", j["lost_frames"].get<int>(), j["skipped_frames"].get<int>());
  std::fprintf(f, "  speed             %.1f FPS (%.1f ms per frame, pipeline only)\n", j["fps"].get<double>(),
               j["mean_frame_ms"].get<double>());
  if (r.ate)
    std::fprintf(f, "  ATE               rmse %.4f m, mean %.4f, median %.4f, max %.4f (%zu poses)\n", r.ate->rmse_m,
                 r.ate->mean_m, r.ate->median_m, r.ate->max_m, r.ate->matched);
  if (r.rpe) std::fprintf(f, "  RPE (1 frame)     %.4f m, %.3f deg\n", r.rpe->trans_rmse_m, r.rpe->rot_rmse_deg);
  if (r.recon)
    std::fprintf(f, "  reconstruction    mean |sdf| %.4f m, p95 %.4f m, completeness %.1f%% (< %.2f m)\n",
                 r.recon->mean_abs_sdf_m, r.recon->p95_abs_sdf_m, 100 * r.recon->completeness, r.recon->threshold_m);
  std::fprintf(f, "  kernel ms/frame  ");
  for (auto it = j["kernel_ms"].begin(); it != j["kernel_ms"].end(); ++it)
    if (it.value().get<double>() >= 0.05) std::fprintf(f, " %s %.1f", it.key().c_str(), it.value().get<double>());
  std::fprintf(f, "\n  outputs in %s/: trajectory.tum%s summary.json%s\n", dir.c_str(),
               r.ate ? " groundtruth.tum" : "",
               r.mesh.vertices.empty() ? "" : " mesh.ply render_final.png render_birdseye.png trajectory_top.png");
}

}  // namespace hf::cli
