// Head-light Lambertian rendering of a vertex/normal map, for a person to look at.
#include <algorithm>
#include <cmath>
#include <string>

#include "hlsfusion/kernels.hpp"
#include "io/outputs.hpp"

namespace hf::io {

/// I = 0.15 + 0.85 |n . normalize(c - v)|: ambient plus a two-sided diffuse term, so surfaces
/// whose normals face away (back faces, flipped normals) are still visible.
Image<Rgb8> shade(const Image<Vec3f>& vertex, const Image<Vec3f>& normal, const Eigen::Vector3f& camera_pos_world) {
  if (vertex.width != normal.width || vertex.height != normal.height || vertex.size() != normal.size())
    throw InputError("shade: vertex map is " + std::to_string(vertex.width) + "x" + std::to_string(vertex.height) +
                     " but normal map is " + std::to_string(normal.width) + "x" + std::to_string(normal.height));
  constexpr Rgb8 kBackground{38, 42, 54};         // dark blue-grey
  constexpr float kSurface[3] = {235, 226, 210};  // neutral warm grey at full light
  constexpr float kAmbient = 0.15f, kDiffuse = 0.85f;

  Image<Rgb8> out(vertex.width, vertex.height, kBackground);
  for (size_t i = 0; i < vertex.size(); ++i) {
    const Vec3f& n = normal.data[i];
    if (!valid_normal(n)) continue;
    const Eigen::Vector3f nv(n.x, n.y, n.z);
    const Eigen::Vector3f to_cam =
        camera_pos_world - Eigen::Vector3f(vertex.data[i].x, vertex.data[i].y, vertex.data[i].z);
    const float nlen = nv.norm(), dlen = to_cam.norm();
    if (!(nlen > 0) || !std::isfinite(nlen) || !std::isfinite(dlen)) continue;
    // A point at the camera centre sees the light head-on.
    const float cos_angle = dlen > 0 ? std::abs(nv.dot(to_cam)) / (nlen * dlen) : 1.0f;
    const float intensity = kAmbient + kDiffuse * std::min(cos_angle, 1.0f);
    out.data[i] = {static_cast<uint8_t>(std::lround(kSurface[0] * intensity)),
                   static_cast<uint8_t>(std::lround(kSurface[1] * intensity)),
                   static_cast<uint8_t>(std::lround(kSurface[2] * intensity))};
  }
  return out;
}

}  // namespace hf::io
