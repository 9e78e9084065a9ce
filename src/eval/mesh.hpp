#pragma once
// Surface extraction from the TSDF (marching cubes) and the triangle mesh it gives.
#include <array>
#include <cstdint>
#include <vector>

#include "hlsfusion/types.hpp"

namespace hf::eval {

struct Mesh {
  std::vector<Eigen::Vector3f> vertices;   ///< metres, volume frame
  std::vector<Eigen::Vector3f> normals;    ///< unit, pointing out of the surface (towards tsdf > 0)
  std::vector<std::array<uint32_t, 3>> triangles;
};

/// Marching cubes over the zero level set, only over cells whose 8 voxels all have weight > 0.
/// Vertices are shared between neighbouring cells; normals from the tsdf gradient.
Mesh marching_cubes(const Volume& vol);

/// Applies a rigid transform to vertices and normals.
Mesh transformed(const Mesh& m, const Eigen::Matrix4d& T);

}  // namespace hf::eval
