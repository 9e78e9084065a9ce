#pragma once
// The KinectFusion frame loop (SLAMBench1 control flow). The pipeline takes frames, not files.
#include <array>
#include <vector>

#include "hlsfusion/config.hpp"
#include "hlsfusion/hw_context.hpp"
#include "hlsfusion/kernels.hpp"

namespace hf {

/// What one stage did this frame.
struct StageResult {
  bool ran = false;
  bool ok = false;
};

struct FrameResult {
  int frame = 0;            ///< 0-based index of frames given to process()
  StageResult preprocess;   ///< mm2m_sample + bilateral_filter
  StageResult track;        ///< pyramid + ICP + check_pose; ok = tracking accepted
  StageResult integrate;
  StageResult raycast;
  Pose pose;                ///< camera to volume frame after this frame
  double residual_rms_m = 0;    ///< of the last ICP iteration at level 0 (0 if not tracked)
  double inlier_fraction = 0;   ///< same
  /// ICP iterations run per pyramid level (0 finest), each one track + reduce + update_pose: the
  /// configured count unless update_pose converged earlier (the FPGA model's per-frame work).
  std::array<int, 3> icp_iterations{};
  std::array<double, kKernelCount> kernel_ms{};  ///< wall time per kernel this frame
  double total_ms = 0;
};

class Pipeline {
 public:
  /// Validates the config, asks every kernel's schedule whether it supports it
  /// (hlsfusion/schedule_support.hpp; throws InputError naming the parameter) and allocates every
  /// buffer once.
  explicit Pipeline(const Config& config, const ScheduleTable& schedules = ScheduleTable());

  /// Processes one frame; the frame's size must be config.input_width x input_height.
  FrameResult process(const DepthFrame& frame);

  /// Camera-to-volume pose.
  const Pose& pose() const { return pose_; }
  const Pose& initial_pose() const { return initial_pose_; }
  /// Sets the starting pose (before the first frame): e.g. the `auto` placement.
  void set_initial_pose(const Pose& p);
  /// Continues mapping from a saved map (before the first frame): the volume, which must have the
  /// config's resolution and size (InputError otherwise), and the camera pose it was left at. The
  /// model is raycast from that pose at once, so the first frame is tracked against it, and the
  /// first four frames are not integrated blindly as they are in an empty volume.
  void load_map(Volume volume, const Pose& pose);
  /// Whether the camera centre lies inside the volume (a camera outside it integrates nothing
  /// until it enters).
  bool camera_in_volume() const;
  const Volume& volume() const { return volume_; }
  const Config& config() const { return config_; }
  const ScheduleTable& schedules() const { return schedules_; }
  /// The hw schedule's state of this pipeline alone: the counts of its hw calls (reset them with
  /// hw_context().reset_counters()) and its AXI buffers. Renders count too.
  hw::HwContext& hw_context() { return hw_; }
  const hw::HwContext& hw_context() const { return hw_; }

  /// Raycasts the model from an arbitrary pose into caller buffers (world-frame vertex/normal),
  /// between depths near_m and far_m along the optical axis. Pictures are not part of the SLAM
  /// loop: a hw raycast is replaced by fast here, so their size is not bound by a design's maxima.
  void render_model(Image<Vec3f>& vertex, Image<Vec3f>& normal, const Pose& pose, const Intrinsics& K,
                    int width, int height, float near_m, float far_m) const;
  /// The latest filtered depth at compute size (metres).
  const Image<float>& filtered_depth() const { return depth_pyramid_[0]; }
  /// The model maps the next frame is tracked against (world-frame raycast from model_pose());
  /// valid once has_model() (from frame 3 on, as SLAMBench).
  const Image<Vec3f>& model_vertex() const { return ref_vertex_; }
  const Image<Vec3f>& model_normal() const { return ref_normal_; }
  const Pose& model_pose() const { return raycast_pose_; }
  bool has_model() const { return have_raycast_; }

  /// Camera-to-volume pose for SLAMBench's init_pose fractions.
  static Pose pose_from_fractions(const Eigen::Vector3f& fractions, float volume_size_m);

 private:
  void preprocess(const DepthFrame& frame, FrameResult& r);
  bool track(FrameResult& r);
  void integrate(FrameResult& r);
  void raycast(FrameResult& r);

  Config config_;
  ScheduleTable schedules_;
  Intrinsics K_;  ///< compute-size intrinsics
  Pose pose_, initial_pose_, raycast_pose_;
  Volume volume_;
  int frame_ = 0;
  bool map_loaded_ = false;    ///< load_map() gave the volume: no bootstrap integration
  bool have_raycast_ = false;  ///< ref maps hold a raycast of the current volume from raycast_pose_

  Image<float> raw_depth_;                 ///< mm2m output, feeds integrate
  std::array<Image<float>, 3> depth_pyramid_;
  std::array<Image<Vec3f>, 3> vertex_, normal_;
  Image<Vec3f> ref_vertex_, ref_normal_;   ///< raycast, world frame
  Image<TrackData> track_data_;
  // mutable: render_model() is const for the model, yet its hw raycast adds to the counts.
  mutable hw::HwContext hw_;
};

}  // namespace hf
