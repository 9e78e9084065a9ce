// The one switch per kernel that routes a call to its schedule.
#include <stdexcept>
#include <string>

#include "kernels/fast.hpp"
#include "hlsfusion/hw_context.hpp"
#include "kernels/hw.hpp"
#include "kernels/ref.hpp"

namespace hf {

namespace {

constexpr const char* kKernelNames[kKernelCount] = {
    "mm2m_sample", "bilateral_filter", "half_sample", "depth2vertex", "vertex2normal", "track",
    "reduce",      "update_pose",      "check_pose",  "integrate",    "raycast"};

/// The context a Schedule::hw call runs in: the caller's, or the calling thread's own.
hw::HwContext& hw_ctx(hw::HwContext* ctx) { return ctx ? *ctx : hw::thread_context(); }

[[noreturn]] void unavailable(Kernel k, Schedule s) {
  throw std::invalid_argument(std::string("kernel ") + kernel_name(k) + " has no '" + schedule_name(s) +
                              "' schedule (available: ref)");
}

}  // namespace

const char* kernel_name(Kernel k) { return kKernelNames[static_cast<int>(k)]; }

const char* schedule_name(Schedule s) {
  switch (s) {
    case Schedule::ref: return "ref";
    case Schedule::fast: return "fast";
    case Schedule::hw: return "hw";
  }
  return "unknown";
}

Schedule parse_schedule(const std::string& s) {
  if (s == "ref") return Schedule::ref;
  if (s == "fast") return Schedule::fast;
  if (s == "hw") return Schedule::hw;
  throw std::invalid_argument("unknown schedule '" + s + "' (expected ref, fast or hw)");
}

Kernel parse_kernel(const std::string& s) {
  for (int i = 0; i < kKernelCount; ++i)
    if (s == kKernelNames[i]) return static_cast<Kernel>(i);
  std::string all;
  for (const char* n : kKernelNames) all += std::string(all.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown kernel '" + s + "' (expected one of: " + all + ")");
}

void mm2m_sample(Image<float>& out, const Image<uint16_t>& in, const Mm2mParams& p, Schedule s, hw::HwContext* ctx) {
  switch (s) {
    case Schedule::ref: ref::mm2m_sample(out, in, p); return;
    case Schedule::fast: fast::mm2m_sample(out, in, p); return;
    case Schedule::hw: hw::mm2m_sample(hw_ctx(ctx), out, in, p); return;
    default: unavailable(Kernel::mm2m_sample, s);
  }
}

void bilateral_filter(Image<float>& out, const Image<float>& in, const BilateralParams& p, Schedule s,
                      hw::HwContext* ctx) {
  switch (s) {
    case Schedule::ref: ref::bilateral_filter(out, in, p); return;
    case Schedule::fast: fast::bilateral_filter(out, in, p); return;
    case Schedule::hw: hw::bilateral_filter(hw_ctx(ctx), out, in, p); return;
    default: unavailable(Kernel::bilateral_filter, s);
  }
}

void half_sample(Image<float>& out, const Image<float>& in, const HalfSampleParams& p, Schedule s, hw::HwContext* ctx) {
  switch (s) {
    case Schedule::ref: ref::half_sample(out, in, p); return;
    case Schedule::fast: fast::half_sample(out, in, p); return;
    case Schedule::hw: hw::half_sample(hw_ctx(ctx), out, in, p); return;
    default: unavailable(Kernel::half_sample, s);
  }
}

void depth2vertex(Image<Vec3f>& out, const Image<float>& depth, const Intrinsics& K, Schedule s, hw::HwContext* ctx) {
  switch (s) {
    case Schedule::ref: ref::depth2vertex(out, depth, K); return;
    case Schedule::fast: fast::depth2vertex(out, depth, K); return;
    case Schedule::hw: hw::depth2vertex(hw_ctx(ctx), out, depth, K); return;
    default: unavailable(Kernel::depth2vertex, s);
  }
}

void vertex2normal(Image<Vec3f>& out, const Image<Vec3f>& vertex, Schedule s, hw::HwContext* ctx) {
  switch (s) {
    case Schedule::ref: ref::vertex2normal(out, vertex); return;
    case Schedule::fast: fast::vertex2normal(out, vertex); return;
    case Schedule::hw: hw::vertex2normal(hw_ctx(ctx), out, vertex); return;
    default: unavailable(Kernel::vertex2normal, s);
  }
}

void track(Image<TrackData>& out, const Image<Vec3f>& vertex, const Image<Vec3f>& normal,
           const Image<Vec3f>& ref_vertex, const Image<Vec3f>& ref_normal, const Pose& pose, const Pose& ref_pose,
           const Intrinsics& ref_K, const TrackParams& p, Schedule s, hw::HwContext* ctx) {
  switch (s) {
    case Schedule::ref: ref::track(out, vertex, normal, ref_vertex, ref_normal, pose, ref_pose, ref_K, p); return;
    case Schedule::fast: fast::track(out, vertex, normal, ref_vertex, ref_normal, pose, ref_pose, ref_K, p); return;
    case Schedule::hw:
      hw::track(hw_ctx(ctx), out, vertex, normal, ref_vertex, ref_normal, pose, ref_pose, ref_K, p);
      return;
    default: unavailable(Kernel::track, s);
  }
}

void reduce(ReduceSums& out, const Image<TrackData>& track, Schedule s, hw::HwContext* ctx) {
  switch (s) {
    case Schedule::ref: ref::reduce(out, track); return;
    case Schedule::fast: fast::reduce(out, track); return;
    case Schedule::hw: hw::reduce(hw_ctx(ctx), out, track); return;
    default: unavailable(Kernel::reduce, s);
  }
}

bool update_pose(Pose& pose, const ReduceSums& sums, const UpdatePoseParams& p, Schedule s) {
  switch (s) {
    case Schedule::ref: return ref::update_pose(pose, sums, p);
    case Schedule::fast: return fast::update_pose(pose, sums, p);
    case Schedule::hw: return ref::update_pose(pose, sums, p);  // CPU in the thesis's system too
    default: unavailable(Kernel::update_pose, s);
  }
}

bool check_pose(Pose& pose, const Pose& old_pose, const ReduceSums& sums, int width, int height,
                const CheckPoseParams& p, Schedule s) {
  switch (s) {
    case Schedule::ref: return ref::check_pose(pose, old_pose, sums, width, height, p);
    case Schedule::fast: return fast::check_pose(pose, old_pose, sums, width, height, p);
    case Schedule::hw: return ref::check_pose(pose, old_pose, sums, width, height, p);  // CPU, as update_pose
    default: unavailable(Kernel::check_pose, s);
  }
}

void integrate(Volume& vol, const Image<float>& depth, const Intrinsics& K, const Pose& pose,
               const IntegrateParams& p, Schedule s, hw::HwContext* ctx) {
  switch (s) {
    case Schedule::ref: ref::integrate(vol, depth, K, pose, p); return;
    case Schedule::fast: fast::integrate(vol, depth, K, pose, p); return;
    case Schedule::hw: hw::integrate(hw_ctx(ctx), vol, depth, K, pose, p); return;
    default: unavailable(Kernel::integrate, s);
  }
}

void raycast(Image<Vec3f>& vertex, Image<Vec3f>& normal, int width, int height, const Volume& vol,
             const Intrinsics& K, const Pose& pose, const RaycastParams& p, Schedule s, hw::HwContext* ctx) {
  switch (s) {
    case Schedule::ref: ref::raycast(vertex, normal, width, height, vol, K, pose, p); return;
    case Schedule::fast: fast::raycast(vertex, normal, width, height, vol, K, pose, p); return;
    case Schedule::hw: hw::raycast(hw_ctx(ctx), vertex, normal, width, height, vol, K, pose, p); return;
    default: unavailable(Kernel::raycast, s);
  }
}

void track_reduce(ReduceSums& out, Image<TrackData>& scratch, const Image<Vec3f>& vertex,
                  const Image<Vec3f>& normal, const Image<Vec3f>& ref_vertex, const Image<Vec3f>& ref_normal,
                  const Pose& pose, const Pose& ref_pose, const Intrinsics& ref_K, const TrackParams& p, Schedule s,
                  hw::HwContext* ctx) {
  switch (s) {
    case Schedule::ref:
      ref::track(scratch, vertex, normal, ref_vertex, ref_normal, pose, ref_pose, ref_K, p);
      ref::reduce(out, scratch);
      return;
    case Schedule::fast: return fast::track_reduce(out, vertex, normal, ref_vertex, ref_normal, pose, ref_pose, ref_K, p);
    case Schedule::hw:  // two accelerators in sequence, the per-pixel results in DRAM between them
      hw::track(hw_ctx(ctx), scratch, vertex, normal, ref_vertex, ref_normal, pose, ref_pose, ref_K, p);
      hw::reduce(hw_ctx(ctx), out, scratch);
      return;
    default: unavailable(Kernel::track, s);
  }
}

}  // namespace hf
