// The KinectFusion frame loop with SLAMBench1's control flow (kfusion.cpp): preprocess every
// frame, track every tracking_rate frames, integrate when tracked (always for the first four
// frames), raycast the model for the next frame from frame 3 on.
#include "hlsfusion/pipeline.hpp"

#include <chrono>
#include <cmath>

#include "hlsfusion/schedule_support.hpp"

namespace hf {

namespace {

/// Times one kernel call into the frame's per-kernel table.
class KernelTimer {
 public:
  KernelTimer(FrameResult& r, Kernel k) : r_(r), k_(k), start_(std::chrono::steady_clock::now()) {}
  ~KernelTimer() {
    r_.kernel_ms[static_cast<int>(k_)] +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  FrameResult& r_;
  Kernel k_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

Pose Pipeline::pose_from_fractions(const Eigen::Vector3f& fractions, float volume_size_m) {
  Pose p = Pose::Identity();
  p.topRightCorner<3, 1>() = fractions * volume_size_m;
  return p;
}

Pipeline::Pipeline(const Config& config, const ScheduleTable& schedules)
    : config_(config), schedules_(schedules) {
  config_.validate();
  check_schedules_support(schedules_, config_);
  K_ = config_.camera.scaled(static_cast<float>(config_.compute_ratio));
  pose_ = initial_pose_ = raycast_pose_ = pose_from_fractions(config_.init_pose, config_.volume_size_m);
  volume_ = Volume(config_.volume_resolution, config_.volume_size_m);
  const int w = config_.compute_width(), h = config_.compute_height();
  raw_depth_.resize(w, h);
  for (int l = 0; l < 3; ++l) {
    depth_pyramid_[l].resize(w >> l, h >> l);
    vertex_[l].resize(w >> l, h >> l);
    normal_[l].resize(w >> l, h >> l);
  }
  ref_vertex_.resize(w, h);
  ref_normal_.resize(w, h, Vec3f{kInvalidNormal, 0, 0});
  track_data_.resize(w, h);
}

void Pipeline::set_initial_pose(const Pose& p) {
  if (frame_ != 0) throw std::logic_error("set_initial_pose must be called before the first frame");
  pose_ = initial_pose_ = raycast_pose_ = p;
}

void Pipeline::load_map(Volume volume, const Pose& pose) {
  if (frame_ != 0) throw std::logic_error("load_map must be called before the first frame");
  if (volume.resolution != config_.volume_resolution || volume.size_m != config_.volume_size_m)
    throw InputError("saved map is " + std::to_string(volume.resolution) + "^3 over " + std::to_string(volume.size_m) +
                     " m, the pipeline was configured for " + std::to_string(config_.volume_resolution) + "^3 over " +
                     std::to_string(config_.volume_size_m) + " m");
  if (!pose.allFinite()) throw InputError("saved map: the camera pose is not finite");
  volume_ = std::move(volume);
  volume_.invalidate_occupancy();
  pose_ = initial_pose_ = pose;
  map_loaded_ = true;
  FrameResult unused;
  raycast(unused);
}

bool Pipeline::camera_in_volume() const {
  const Eigen::Vector3f c = pose_.topRightCorner<3, 1>();
  return (c.array() >= 0.0f).all() && (c.array() <= config_.volume_size_m).all();
}

FrameResult Pipeline::process(const DepthFrame& frame) {
  if (frame.depth.width != config_.input_width || frame.depth.height != config_.input_height)
    throw InputError("frame " + std::to_string(frame_) + " is " + std::to_string(frame.depth.width) + "x" +
                     std::to_string(frame.depth.height) + ", the pipeline was configured for " +
                     std::to_string(config_.input_width) + "x" + std::to_string(config_.input_height));
  const auto start = std::chrono::steady_clock::now();
  FrameResult r;
  r.frame = frame_;
  preprocess(frame, r);
  const bool tracked = track(r);
  // SLAMBench integrates the first four frames whatever tracking says, to bootstrap the model.
  if ((tracked && frame_ % config_.integration_rate == 0) || (frame_ <= 3 && !map_loaded_)) integrate(r);
  // SLAMBench raycasts every frame from frame 3 on; a raycast from the same pose into the same
  // volume would give the same maps bit for bit, so it is skipped (it halves raycast time at
  // tracking rate 2, where every other frame neither tracks nor integrates).
  const bool model_changed = r.integrate.ran || !pose_.isApprox(raycast_pose_, 0.0f) || !have_raycast_;
  if ((frame_ > 2 || map_loaded_) && model_changed) raycast(r);
  r.pose = pose_;
  r.total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ++frame_;
  return r;
}

void Pipeline::preprocess(const DepthFrame& frame, FrameResult& r) {
  {
    KernelTimer t(r, Kernel::mm2m_sample);
    mm2m_sample(raw_depth_, frame.depth, Mm2mParams{config_.compute_ratio, frame.units_per_metre},
                schedules_[Kernel::mm2m_sample], &hw_);
  }
  {
    KernelTimer t(r, Kernel::bilateral_filter);
    bilateral_filter(depth_pyramid_[0], raw_depth_,
                     BilateralParams{config_.bilateral_radius, config_.bilateral_gaussian_delta,
                                     config_.bilateral_e_delta_m},
                     schedules_[Kernel::bilateral_filter], &hw_);
  }
  r.preprocess = {true, true};
}

bool Pipeline::track(FrameResult& r) {
  if (frame_ % config_.tracking_rate != 0) return false;
  r.track.ran = true;
  {
    KernelTimer t(r, Kernel::half_sample);
    for (int l = 1; l < 3; ++l)
      half_sample(depth_pyramid_[l], depth_pyramid_[l - 1], HalfSampleParams{config_.bilateral_e_delta_m},
                  schedules_[Kernel::half_sample], &hw_);
  }
  for (int l = 0; l < 3; ++l) {
    {
      KernelTimer t(r, Kernel::depth2vertex);
      depth2vertex(vertex_[l], depth_pyramid_[l], K_.level(l), schedules_[Kernel::depth2vertex], &hw_);
    }
    KernelTimer t(r, Kernel::vertex2normal);
    vertex2normal(normal_[l], vertex_[l], schedules_[Kernel::vertex2normal], &hw_);
  }

  const Pose old_pose = pose_;
  const TrackParams tp{config_.dist_threshold_m, config_.normal_threshold};
  const UpdatePoseParams up{config_.icp_threshold};
  ReduceSums sums;
  // Coarse to fine; every level associates against the full-size model maps.
  for (int l = 2; l >= 0; --l) {
    for (int it = 0; it < config_.pyramid_iterations[l]; ++it) {
      ++r.icp_iterations[l];
      if (schedules_[Kernel::track] == schedules_[Kernel::reduce] && schedules_[Kernel::track] != Schedule::ref) {
        // One optimised schedule for both: let it fuse them (fast writes no per-pixel image); the
        // pair's time is booked under track. ref keeps them apart so each is timed.
        KernelTimer t(r, Kernel::track);
        track_reduce(sums, track_data_, vertex_[l], normal_[l], ref_vertex_, ref_normal_, pose_, raycast_pose_, K_,
                     tp, schedules_[Kernel::track], &hw_);
      } else {
        {
          KernelTimer t(r, Kernel::track);
          hf::track(track_data_, vertex_[l], normal_[l], ref_vertex_, ref_normal_, pose_, raycast_pose_, K_, tp,
                    schedules_[Kernel::track], &hw_);
        }
        KernelTimer t(r, Kernel::reduce);
        reduce(sums, track_data_, schedules_[Kernel::reduce], &hw_);
      }
      KernelTimer t(r, Kernel::update_pose);
      if (update_pose(pose_, sums, up, schedules_[Kernel::update_pose])) break;
    }
  }
  // check_pose judges the last reduction (level 0), as SLAMBench does.
  KernelTimer t(r, Kernel::check_pose);
  const int w = config_.compute_width(), h = config_.compute_height();
  r.track.ok = check_pose(pose_, old_pose, sums, w, h,
                          CheckPoseParams{config_.max_residual_rms_m, config_.track_threshold},
                          schedules_[Kernel::check_pose]);
  // Garbage depth (random values, a flat wall at the far limit) can drive the solve to a
  // non-finite pose whose sums still pass; such a pose is never kept.
  if (!pose_.allFinite()) {
    pose_ = old_pose;
    r.track.ok = false;
  }
  if (sums.inliers() > 0) r.residual_rms_m = std::sqrt(sums.error_sq() / sums.inliers());
  r.inlier_fraction = sums.inliers() / (static_cast<double>(w) * h);
  return r.track.ok;
}

void Pipeline::integrate(FrameResult& r) {
  KernelTimer t(r, Kernel::integrate);
  hf::integrate(volume_, raw_depth_, K_, pose_, IntegrateParams{config_.mu_m, config_.max_weight},
                schedules_[Kernel::integrate], &hw_);
  r.integrate = {true, true};
}

void Pipeline::raycast(FrameResult& r) {
  KernelTimer t(r, Kernel::raycast);
  raycast_pose_ = pose_;
  hf::raycast(ref_vertex_, ref_normal_, config_.compute_width(), config_.compute_height(), volume_, K_, pose_,
              RaycastParams{config_.mu_m, config_.near_plane_m, config_.far_plane_m}, schedules_[Kernel::raycast],
              &hw_);
  r.raycast = {true, true};
  have_raycast_ = true;
}

void Pipeline::render_model(Image<Vec3f>& vertex, Image<Vec3f>& normal, const Pose& pose, const Intrinsics& K,
                            int width, int height, float near_m, float far_m) const {
  const Schedule s = schedules_[Kernel::raycast] == Schedule::hw ? Schedule::fast : schedules_[Kernel::raycast];
  hf::raycast(vertex, normal, width, height, volume_, K, pose, RaycastParams{config_.mu_m, near_m, far_m}, s);
}

}  // namespace hf
