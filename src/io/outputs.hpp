#pragma once
// Files a person looks at: PLY meshes, shaded renders, a top-view trajectory plot.
#include <string>

#include "eval/mesh.hpp"
#include "io/png.hpp"

namespace hf::io {

/// Binary little-endian PLY with vertex positions, normals and triangle faces.
void write_ply(const std::string& path, const eval::Mesh& mesh);

/// Reads the vertices (and normals, when present) of an ascii or binary_little_endian PLY whose
/// first element is `vertex`; faces are ignored. InputError names the file and the problem.
eval::Mesh read_ply_vertices(const std::string& path);

/// Lambertian shading of a (world-frame) vertex/normal map as seen from `camera_pos_world`
/// with a head light; invalid normals (x == kInvalidNormal) render as background.
Image<Rgb8> shade(const Image<Vec3f>& vertex, const Image<Vec3f>& normal, const Eigen::Vector3f& camera_pos_world);

/// Top view (x right, z up the page) of the estimated (and, if non-empty, ground-truth, already
/// aligned into the same frame) camera positions, with axes, a metre grid and a legend.
Image<Rgb8> plot_trajectories_top(const Trajectory& estimate, const Trajectory& gt_aligned, int width = 800,
                                  int height = 800);

}  // namespace hf::io
