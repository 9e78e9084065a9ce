// SyntheticScene: the room's signed distance, and points sampled on its visible surfaces.
#include <algorithm>
#include <cmath>

#include "io/synthetic/counter_rng.hpp"
#include "io/synthetic/scene_impl.hpp"

namespace hf::io {
namespace {

using synth::Primitive;
using synth::Shape;

/// A surface to sample: a primitive's boundary, or a room/recess box seen from inside.
struct SampledSurface {
  Primitive prim;
  bool inward = false;  ///< free space is inside the box (room shell, recess)
  double area = 0;
};

double surface_area(const Primitive& p) {
  const double x = p.half.x(), y = p.half.y(), z = p.half.z();
  switch (p.shape) {
    case Shape::box: return 8.0 * (x * y + y * z + x * z);
    case Shape::cylinder: return 2.0 * M_PI * x * (2.0 * y) + 2.0 * M_PI * x * x;
    case Shape::sphere: return 4.0 * M_PI * x * x;
  }
  return 0;
}

/// A uniformly distributed point on the primitive's boundary and its outward normal (local frame).
void sample_local(const Primitive& p, synth::SplitMix64& rng, Eigen::Vector3f& q, Eigen::Vector3f& n) {
  const Eigen::Vector3f h = p.half;
  auto sym = [&](float extent) { return static_cast<float>((2.0 * rng.uniform() - 1.0) * extent); };
  switch (p.shape) {
    case Shape::box: {
      const double a[3] = {h.y() * h.z(), h.x() * h.z(), h.x() * h.y()};  // face area per axis
      const double r = rng.uniform() * (a[0] + a[1] + a[2]);
      const int axis = r < a[0] ? 0 : (r < a[0] + a[1] ? 1 : 2);
      const float side = rng.uniform() < 0.5 ? -1.0f : 1.0f;
      q = Eigen::Vector3f(sym(h.x()), sym(h.y()), sym(h.z()));
      q[axis] = side * h[axis];
      n = Eigen::Vector3f::Zero();
      n[axis] = side;
      return;
    }
    case Shape::cylinder: {
      const double r = h.x(), hh = h.y();
      const double side = 2.0 * M_PI * r * 2.0 * hh, caps = 2.0 * M_PI * r * r;
      if (rng.uniform() * (side + caps) < side) {
        const double phi = 2.0 * M_PI * rng.uniform();
        n = Eigen::Vector3f(static_cast<float>(std::cos(phi)), 0, static_cast<float>(std::sin(phi)));
        q = static_cast<float>(r) * n;
        q.y() = sym(h.y());
      } else {
        const double rho = r * std::sqrt(rng.uniform()), phi = 2.0 * M_PI * rng.uniform();
        const float s = rng.uniform() < 0.5 ? -1.0f : 1.0f;
        q = Eigen::Vector3f(static_cast<float>(rho * std::cos(phi)), s * h.y(), static_cast<float>(rho * std::sin(phi)));
        n = Eigen::Vector3f(0, s, 0);
      }
      return;
    }
    case Shape::sphere: {
      const double z = 2.0 * rng.uniform() - 1.0, phi = 2.0 * M_PI * rng.uniform();
      const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
      n = Eigen::Vector3f(static_cast<float>(s * std::cos(phi)), static_cast<float>(z), static_cast<float>(s * std::sin(phi)));
      q = h.x() * n;
      return;
    }
  }
}

Primitive axis_box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  Primitive p;
  p.centre = 0.5f * (lo + hi);
  p.half = 0.5f * (hi - lo);
  return p;
}

}  // namespace

const char* scene_layout_name(SceneLayout layout) {
  return layout == SceneLayout::office ? "office" : "living_room";
}

SceneLayout parse_scene_layout(const std::string& name) {
  if (name == "living_room") return SceneLayout::living_room;
  if (name == "office") return SceneLayout::office;
  throw InputError("unknown synthetic scene '" + name + "' (choices: living_room, office)");
}

SyntheticScene::SyntheticScene(SceneLayout layout) : impl_(std::make_unique<Impl>()), layout_(layout) {
  if (layout == SceneLayout::office) synth::build_office(*impl_);
  else synth::build_living_room(*impl_);
}

Eigen::AlignedBox3f SyntheticScene::room_box() const { return Eigen::AlignedBox3f(impl_->room.lo, impl_->room.hi); }
SyntheticScene::~SyntheticScene() = default;

float SyntheticScene::sdf(const Eigen::Vector3f& p_world) const { return impl_->sdf(p_world); }

size_t SyntheticScene::object_count() const { return impl_->objects.size(); }

std::vector<Eigen::Vector3f> SyntheticScene::sample_surface(size_t n, uint64_t seed) const {
  std::vector<SampledSurface> surfaces;
  surfaces.push_back({axis_box(impl_->room.lo, impl_->room.hi), true, 0});
  for (const synth::Recess& r : impl_->room.recesses) surfaces.push_back({axis_box(r.lo, r.hi), true, 0});
  for (const Primitive& p : impl_->prims) surfaces.push_back({p, false, 0});
  std::vector<double> cumulative;
  double total = 0;
  for (SampledSurface& s : surfaces) {
    s.area = surface_area(s.prim);
    total += s.area;
    cumulative.push_back(total);
  }

  // Area-weighted candidates, kept only where the point is on the scene's boundary (not buried in
  // another solid or behind a wall) and has free space just outside it (not a face pressed against
  // a wall or the floor): |sdf(p)| < 1 mm and sdf(p + 3 mm n) > 1.5 mm.
  constexpr float kOnSurface = 1e-3f, kProbe = 3e-3f, kProbeFree = 1.5e-3f;
  synth::SplitMix64 rng(seed);
  std::vector<Eigen::Vector3f> points;
  points.reserve(n);
  const size_t max_tries = 100 * n + 1000;
  for (size_t tries = 0; points.size() < n && tries < max_tries; ++tries) {
    const double r = rng.uniform() * total;
    const size_t k = std::min(surfaces.size() - 1, static_cast<size_t>(std::lower_bound(cumulative.begin(), cumulative.end(), r) -
                                                                     cumulative.begin()));
    const SampledSurface& s = surfaces[k];
    Eigen::Vector3f q = Eigen::Vector3f::Zero(), nl = Eigen::Vector3f::UnitY();
    sample_local(s.prim, rng, q, nl);
    const Eigen::Vector3f p = s.prim.rot * q + s.prim.centre;
    Eigen::Vector3f normal = s.prim.rot * nl;
    if (s.inward) normal = -normal;
    if (std::abs(impl_->sdf(p)) < kOnSurface && impl_->sdf(p + kProbe * normal) > kProbeFree) points.push_back(p);
  }
  return points;
}

}  // namespace hf::io
