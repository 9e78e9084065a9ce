// Generated camera paths: three families defined on the room box alone, so the same motion runs
// in every layout (docs/synthetic.md). Each keeps about a metre from the walls it works along,
// moves 6-11 mm and under half a degree per frame (lr2: 9.6 mm mean), and eases in and out with
// a smooth sinusoidal wobble so that no frame jerks. Camera convention x right, y down, z forward.
#include <cmath>

#include "io/synthetic/synthetic.hpp"

namespace hf::io {
namespace {

constexpr float kDeg = static_cast<float>(M_PI) / 180.0f;

/// Camera to world at `position`, turned by yaw about world y (0: looking along +z, 90: along
/// +x), then pitched about its own x (positive: looking down, towards the floor).
Eigen::Matrix4d camera_pose(const Eigen::Vector3f& position, float yaw_deg, float pitch_deg) {
  const float yaw = yaw_deg * kDeg, pitch = pitch_deg * kDeg;
  const Eigen::Vector3f forward0(std::sin(yaw), 0.0f, std::cos(yaw)), right(std::cos(yaw), 0.0f, -std::sin(yaw));
  const Eigen::Vector3f down0 = Eigen::Vector3f::UnitY();
  const Eigen::Vector3f forward = forward0 * std::cos(pitch) + down0 * std::sin(pitch);
  const Eigen::Vector3f down = down0 * std::cos(pitch) - forward0 * std::sin(pitch);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 1>(0, 0) = right.cast<double>();
  m.block<3, 1>(0, 1) = down.cast<double>();
  m.block<3, 1>(0, 2) = forward.cast<double>();
  m.block<3, 1>(0, 3) = position.cast<double>();
  return m;
}

/// Eases s in [0, 1] with zero speed at both ends (smoothstep).
float ease(float s) { return s * s * (3.0f - 2.0f * s); }

}  // namespace

const std::vector<std::string>& camera_path_families() {
  static const std::vector<std::string> families = {"across", "closeup", "grazing"};
  return families;
}

Trajectory camera_path(const std::string& family, const SyntheticScene& scene, size_t frames, double fps) {
  bool known = false;
  for (const std::string& f : camera_path_families()) known |= f == family;
  if (!known) throw InputError("unknown synthetic camera path '" + family + "' (choices: across, closeup, grazing)");
  const Eigen::AlignedBox3f box = scene.room_box();
  const Eigen::Vector3f lo = box.min(), hi = box.max();
  const float floor_y = hi.y();  // y points down: the floor is the box's largest y
  Trajectory traj;
  traj.reserve(frames);
  for (size_t i = 0; i < frames; ++i) {
    const float s = frames > 1 ? static_cast<float>(i) / static_cast<float>(frames - 1) : 0.0f;
    const float e = ease(s), wob = std::sin(2.0f * static_cast<float>(M_PI) * 1.5f * s);
    Eigen::Vector3f pos;
    float yaw = 0, pitch = 0;
    if (family == "across") {
      // Along the back wall, 0.9 m from it, 1.55 m high, always looking at the far wall's
      // opposite end: diagonals of 5-7 m, beyond the raycast's 4 m far plane.
      pos = {lo.x() + 1.0f + e * (hi.x() - lo.x() - 2.0f), floor_y - 1.55f + 0.05f * wob, lo.z() + 0.9f};
      const Eigen::Vector3f target(hi.x() - 0.5f - e * (hi.x() - lo.x() - 1.0f), floor_y - 1.0f, hi.z() - 0.2f);
      const Eigen::Vector3f d = target - pos;
      yaw = std::atan2(d.x(), d.z()) / kDeg;
      pitch = std::atan2(d.y(), std::hypot(d.x(), d.z())) / kDeg + 3.0f * wob;
    } else if (family == "closeup") {
      // Facing the +x wall (and what stands against it) from 0.9-1.1 m, moving 1.7 m along it.
      pos = {hi.x() - 1.0f + 0.1f * wob, floor_y - 1.35f + 0.05f * wob, lo.z() + 0.9f + e * 1.7f};
      yaw = 90.0f + 12.0f * std::sin(2.0f * static_cast<float>(M_PI) * s);
      pitch = 5.0f + 4.0f * wob;
    } else {  // grazing
      // 0.9 m from the -x wall, 1.6 m high, looking along it and turned 20-30 degrees towards
      // it: the wall fills the left of the view at 60-85 degrees incidence.
      pos = {lo.x() + 0.9f, floor_y - 1.6f + 0.04f * wob, lo.z() + 0.9f + e * 2.4f};
      yaw = -25.0f + 5.0f * wob;
      pitch = 8.0f;
    }
    TimedPose p;
    p.timestamp_s = static_cast<double>(i) / fps;
    p.pose = camera_pose(pos, yaw, pitch);
    traj.push_back(p);
  }
  return traj;
}

}  // namespace hf::io
