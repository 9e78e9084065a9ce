#pragma once
// The synthetic room as data: an axis-aligned room box (floor, ceiling, four walls) with
// recesses cut into its walls (door, window), plus furniture made of oriented primitives.
// Shared by the scene (sdf, surface samples) and the renderer (culling, sphere tracing).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "io/synthetic/scene_math.hpp"
#include "io/synthetic/synthetic.hpp"

namespace hf::io::synth {

enum class Shape : uint8_t { box, cylinder, sphere };

/// One solid: a box, a y-axis cylinder or a sphere in its own frame (world = rot * local + centre).
struct Primitive {
  Shape shape = Shape::box;
  Eigen::Matrix3f rot = Eigen::Matrix3f::Identity();  ///< local to world
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();   ///< m, world
  /// Half extents of the local bounding box: box (hx, hy, hz), cylinder (r, half height, r), sphere (r, r, r).
  Eigen::Vector3f half = Eigen::Vector3f::Zero();
  int object = 0;  ///< index into Impl::objects

  float local_sdf(float x, float y, float z) const {
    switch (shape) {
      case Shape::box: return box_sdf(x, y, z, half.x(), half.y(), half.z());
      case Shape::cylinder: return cylinder_sdf(x, y, z, half.x(), half.y());
      case Shape::sphere: return sphere_sdf(x, y, z, half.x());
    }
    return 0.0f;
  }
  float local_sdf(const Eigen::Vector3f& q) const { return local_sdf(q.x(), q.y(), q.z()); }
  Eigen::Vector3f local_gradient(const Eigen::Vector3f& q) const {
    switch (shape) {
      case Shape::box: return box_gradient(q, half);
      case Shape::cylinder: return cylinder_gradient(q, half.x(), half.y());
      case Shape::sphere: return sphere_gradient(q);
    }
    return Eigen::Vector3f::UnitY();
  }
  Eigen::Vector3f to_local(const Eigen::Vector3f& p) const { return rot.transpose() * (p - centre); }
  float sdf(const Eigen::Vector3f& p) const { return local_sdf(to_local(p)); }
};

/// Free space added to the room behind a wall opening: an axis-aligned box that overlaps the
/// room slightly, so the union of room and recess is connected.
struct Recess {
  Eigen::Vector3f lo, hi;
};

/// The room's free space: the box [lo, hi] united with its recesses.
struct Room {
  Eigen::Vector3f lo, hi;
  std::vector<Recess> recesses;

  /// Positive inside free space: max(-box_sdf(room), -box_sdf(recess_i)). The max of exact
  /// distances is a lower bound on the distance to the union's boundary, so stepping stays safe.
  float free_sdf(const Eigen::Vector3f& p) const {
    float d = -box_sdf(p - 0.5f * (lo + hi), 0.5f * (hi - lo));
    for (const Recess& r : recesses) d = std::max(d, -box_sdf(p - 0.5f * (r.lo + r.hi), 0.5f * (r.hi - r.lo)));
    return d;
  }
};

}  // namespace hf::io::synth

namespace hf::io {

struct SyntheticScene::Impl {
  synth::Room room;
  std::vector<synth::Primitive> prims;
  std::vector<std::string> objects;  ///< names; "room" (walls, floor, ceiling) is objects[0]

  /// Scene SDF: min(room free space, min_i primitive_i) — positive in free space.
  float sdf(const Eigen::Vector3f& p) const {
    float d = room.free_sdf(p);
    for (const synth::Primitive& pr : prims) d = std::min(d, pr.sdf(p));
    return d;
  }
};

namespace synth {
/// Fill the scene with the living room / the office described in docs/synthetic.md.
void build_living_room(SyntheticScene::Impl& scene);
void build_office(SyntheticScene::Impl& scene);
}  // namespace synth

}  // namespace hf::io
