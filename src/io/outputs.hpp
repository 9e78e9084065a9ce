#pragma once
// Files a person looks at: PLY meshes, shaded renders, a top-view trajectory plot, a Gantt chart.
#include <string>
#include <vector>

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

/// One bar of a Gantt chart: `row` names its line, `group` picks its colour (e.g. the pyramid
/// level), `label` is drawn inside when it fits. Times in any unit, the same for all bars.
struct GanttBar {
  std::string row;
  std::string label;
  int group = 0;
  double start = 0, end = 0;
};

/// A Gantt chart: one line per distinct row (in order of first appearance), time on x from
/// t0 to t1 with a labelled axis in `unit`, a legend naming the groups (`group_names`[g]), a title.
Image<Rgb8> plot_gantt(const std::vector<GanttBar>& bars, const std::vector<std::string>& group_names,
                       const std::string& title, const std::string& unit, double t0, double t1, int width = 1400);

}  // namespace hf::io
