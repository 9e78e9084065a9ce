#pragma once
// Kernel dispatch: one free function per kernel, output first, one Params struct per kernel,
// and the schedule that runs it (ref: the oracle; fast: multi-threaded CPU; hw: the HLS design,
// C-simulated). update_pose and check_pose have no hw design (the thesis's system runs them on
// the ARM): Schedule::hw runs their ref. Asking for a schedule a kernel lacks throws
// std::invalid_argument naming the kernel and the schedule.
// The hw schedule's buffers and counts live in a caller-owned hw::HwContext (hw_context.hpp),
// passed as every hw-capable kernel's last argument `ctx`; ref and fast ignore it. With ctx
// null, Schedule::hw uses the calling thread's own context (hw::thread_context()), so callers
// that never read counts need not hold one and two threads still never share one.
#include <array>
#include <string>

#include "hlsfusion/types.hpp"

namespace hf {

enum class Schedule { ref, fast, hw };

namespace hw {
class HwContext;  // the hw schedule's caller-owned state: hlsfusion/hw_context.hpp
}

enum class Kernel {
  mm2m_sample,
  bilateral_filter,
  half_sample,
  depth2vertex,
  vertex2normal,
  track,
  reduce,
  update_pose,
  check_pose,
  integrate,
  raycast,
};
constexpr int kKernelCount = 11;

const char* kernel_name(Kernel k);
const char* schedule_name(Schedule s);
/// Parses "ref" / "fast" / "hw"; throws std::invalid_argument otherwise.
Schedule parse_schedule(const std::string& s);
/// Parses a thesis kernel name ("bilateral_filter"); throws std::invalid_argument otherwise.
Kernel parse_kernel(const std::string& s);

/// Whether the kernel has an HLS design (all but update_pose and check_pose).
constexpr bool has_hw_design(Kernel k) { return k != Kernel::update_pose && k != Kernel::check_pose; }

/// Which schedule runs each kernel; the pipeline holds one so kernels can be swapped one at a time.
struct ScheduleTable {
  std::array<Schedule, kKernelCount> of{};
  ScheduleTable() { of.fill(Schedule::ref); }
  /// Every kernel on `all`; for hw, the two CPU-only kernels stay on ref (see has_hw_design).
  explicit ScheduleTable(Schedule all) {
    for (int k = 0; k < kKernelCount; ++k)
      of[k] = all == Schedule::hw && !has_hw_design(static_cast<Kernel>(k)) ? Schedule::ref : all;
  }
  Schedule operator[](Kernel k) const { return of[static_cast<int>(k)]; }
  Schedule& operator[](Kernel k) { return of[static_cast<int>(k)]; }
};

/// Normals whose x equals this are invalid (SLAMBench's INVALID convention).
constexpr float kInvalidNormal = -2.0f;
inline bool valid_normal(const Vec3f& n) { return n.x != kInvalidNormal; }

// ---------------------------------------------------------------------------------------------
struct Mm2mParams {
  int ratio = 2;                    ///< input px per output px
  float units_per_metre = 1000.0f;  ///< raw depth units per metre
};
/// out(x, y) = in(x*ratio, y*ratio) / units_per_metre (SPEC mm2m_sample). out is resized.
void mm2m_sample(Image<float>& out, const Image<uint16_t>& in, const Mm2mParams& p, Schedule s = Schedule::ref,
        hw::HwContext* ctx = nullptr);

struct BilateralParams {
  int radius = 2;                ///< px
  float gaussian_delta = 4.0f;   ///< px, spatial sigma
  float e_delta_m = 0.1f;        ///< metres, range sigma
};
void bilateral_filter(Image<float>& out, const Image<float>& in, const BilateralParams& p,
                      Schedule s = Schedule::ref,
        hw::HwContext* ctx = nullptr);

struct HalfSampleParams {
  float e_delta_m = 0.1f;  ///< metres; pixels further than 3 * e_delta from the block's top-left are dropped
};
/// out is (in.width / 2) x (in.height / 2).
void half_sample(Image<float>& out, const Image<float>& in, const HalfSampleParams& p, Schedule s = Schedule::ref,
        hw::HwContext* ctx = nullptr);

/// v = d * K^-1 (x, y, 1); d = 0 -> v = 0. out is resized to depth's size.
void depth2vertex(Image<Vec3f>& out, const Image<float>& depth, const Intrinsics& K, Schedule s = Schedule::ref,
        hw::HwContext* ctx = nullptr);

/// Cross product of central differences; invalid normals have x = kInvalidNormal.
void vertex2normal(Image<Vec3f>& out, const Image<Vec3f>& vertex, Schedule s = Schedule::ref,
        hw::HwContext* ctx = nullptr);

/// Per-pixel ICP association result (SLAMBench TrackData).
struct TrackData {
  int result = 0;    ///< 1 inlier; -1 no input, -2 outside image, -3 no model normal, -4 too far, -5 normals disagree
  float error = 0;   ///< n_ref . (v_ref - T v), metres
  float J[6] = {};   ///< d error / d xi, xi = (translation, rotation)
};
struct TrackParams {
  float dist_threshold_m = 0.1f;
  float normal_threshold = 0.8f;
};
/// Associates the current frame's vertex/normal (camera frame) with the model maps (world frame,
/// rendered from `ref_pose` with intrinsics `ref_K`). `pose` is the current camera-to-world estimate.
void track(Image<TrackData>& out, const Image<Vec3f>& vertex, const Image<Vec3f>& normal,
           const Image<Vec3f>& ref_vertex, const Image<Vec3f>& ref_normal, const Pose& pose,
           const Pose& ref_pose, const Intrinsics& ref_K, const TrackParams& p, Schedule s = Schedule::ref,
        hw::HwContext* ctx = nullptr);

/// The 32 sums of reduce: [0] sum e^2, [1..6] J^T e, [7..27] upper triangle of J^T J (row-major),
/// [28] inliers, [29] count of -4, [30] count of -5, [31] other failures.
struct ReduceSums {
  std::array<double, 32> v{};
  double error_sq() const { return v[0]; }
  double inliers() const { return v[28]; }
};
void reduce(ReduceSums& out, const Image<TrackData>& track, Schedule s = Schedule::ref,
        hw::HwContext* ctx = nullptr);

/// track then reduce in one call. ref writes the per-pixel results into `scratch` and reduces
/// them; fast fuses the two (no per-pixel image, per-thread partial sums) and leaves `scratch`
/// untouched.
void track_reduce(ReduceSums& out, Image<TrackData>& scratch, const Image<Vec3f>& vertex,
                  const Image<Vec3f>& normal, const Image<Vec3f>& ref_vertex, const Image<Vec3f>& ref_normal,
                  const Pose& pose, const Pose& ref_pose, const Intrinsics& ref_K, const TrackParams& p,
                  Schedule s = Schedule::ref,
        hw::HwContext* ctx = nullptr);

struct UpdatePoseParams {
  float icp_threshold = 1e-5f;
};
/// Solves J^T J xi = J^T e, pose = exp(xi) * pose. Returns true when |xi| < icp_threshold
/// (the level has converged). A singular or non-finite system leaves the pose unchanged and returns true.
bool update_pose(Pose& pose, const ReduceSums& sums, const UpdatePoseParams& p, Schedule s = Schedule::ref);

struct CheckPoseParams {
  float max_residual_rms_m = 2e-2f;
  float track_threshold = 0.15f;  ///< minimum inliers / pixels
};
/// Returns true if tracking succeeded; otherwise sets pose = old_pose and returns false.
bool check_pose(Pose& pose, const Pose& old_pose, const ReduceSums& sums, int width, int height,
                const CheckPoseParams& p, Schedule s = Schedule::ref);

struct IntegrateParams {
  float mu_m = 0.1f;
  int max_weight = 100;
};
/// Fuses `depth` (metres, compute size, intrinsics K) seen from `pose` (camera to world) into vol.
void integrate(Volume& vol, const Image<float>& depth, const Intrinsics& K, const Pose& pose,
               const IntegrateParams& p, Schedule s = Schedule::ref,
        hw::HwContext* ctx = nullptr);

struct RaycastParams {
  float mu_m = 0.1f;
  float near_m = 0.4f;
  float far_m = 4.0f;
};
/// Renders world-frame vertex and normal maps of the zero crossing seen from `pose`; misses give
/// vertex 0 and an invalid normal. Output size is width x height.
void raycast(Image<Vec3f>& vertex, Image<Vec3f>& normal, int width, int height, const Volume& vol,
             const Intrinsics& K, const Pose& pose, const RaycastParams& p, Schedule s = Schedule::ref,
        hw::HwContext* ctx = nullptr);

}  // namespace hf
