// Marching cubes over the TSDF zero level set, and rigid transforms of the resulting mesh.
//
// Cells are processed layer by layer along z. Each layer keeps the vertex ids of the x/y edges on
// its two voxel planes and of its z edges, so a vertex on a grid edge is made exactly once. Threads
// take contiguous runs of layers; the vertices a run makes on its first plane are merged with the
// previous run's last plane afterwards, so the output is identical to a serial pass whatever the
// thread count.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "eval/marching_cubes_tables.hpp"
#include "eval/mesh.hpp"

namespace hf::eval {
namespace {

constexpr int32_t kNone = -1;

/// Where an MC edge's vertex id is stored: which plane array, the base corner offset, the axis.
struct EdgeSlot {
  int plane;  // 0: lower voxel plane (x/y edge), 1: upper voxel plane (x/y edge), 2: z edge
  int dx, dy;
  int axis;  // 0 x, 1 y, 2 z
};

EdgeSlot edge_slot(int e) {
  const int* a = mc::kCorner[mc::kEdgeCorners[e][0]];
  const int* b = mc::kCorner[mc::kEdgeCorners[e][1]];
  int base[3], axis = 0;
  for (int k = 0; k < 3; ++k) {
    base[k] = std::min(a[k], b[k]);
    if (a[k] != b[k]) axis = k;
  }
  return {axis == 2 ? 2 : base[2], base[0], base[1], axis};
}

/// Trilinear tsdf at p given in voxel-centre units (voxel i's centre at i), clamped to the grid.
/// SLAMBench interp(): the same interpolation the raycast uses.
float trilinear(const Volume& vol, const Eigen::Vector3f& p) {
  const int n = vol.resolution;
  int i0[3];
  float f[3];
  for (int k = 0; k < 3; ++k) {
    const float c = std::clamp(p[k], 0.0f, static_cast<float>(n - 1));
    i0[k] = std::min(static_cast<int>(std::floor(c)), n - 2);
    f[k] = c - static_cast<float>(i0[k]);
  }
  auto v = [&](int dx, int dy, int dz) { return vol.at(i0[0] + dx, i0[1] + dy, i0[2] + dz).tsdf_float(); };
  const float c00 = v(0, 0, 0) * (1 - f[0]) + v(1, 0, 0) * f[0];
  const float c10 = v(0, 1, 0) * (1 - f[0]) + v(1, 1, 0) * f[0];
  const float c01 = v(0, 0, 1) * (1 - f[0]) + v(1, 0, 1) * f[0];
  const float c11 = v(0, 1, 1) * (1 - f[0]) + v(1, 1, 1) * f[0];
  const float c0 = c00 * (1 - f[1]) + c10 * f[1];
  const float c1 = c01 * (1 - f[1]) + c11 * f[1];
  return c0 * (1 - f[2]) + c1 * f[2];
}

/// Unit normal = normalize(grad tsdf), central differences of the trilinear tsdf one voxel apart
/// (one-sided at the volume border, so a linear field gives its exact gradient everywhere); it
/// points towards increasing tsdf (free space). `fallback` is used where the gradient vanishes.
Eigen::Vector3f surface_normal(const Volume& vol, const Eigen::Vector3f& p, const Eigen::Vector3f& fallback) {
  const float top = static_cast<float>(vol.resolution - 1);
  Eigen::Vector3f g;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3f lo = p, hi = p;
    lo[k] = std::max(p[k] - 1.0f, 0.0f);
    hi[k] = std::min(p[k] + 1.0f, top);
    g[k] = (trilinear(vol, hi) - trilinear(vol, lo)) / (hi[k] - lo[k]);
  }
  const float len = g.norm();
  if (!(len > 1e-12f) || !std::isfinite(len)) return fallback;
  return g / len;
}

struct Run {
  std::vector<Eigen::Vector3f> vertices, normals;
  std::vector<std::array<uint32_t, 3>> triangles;
  std::vector<int32_t> first_plane;  // local ids of vertices on the run's first voxel plane
  std::vector<int32_t> last_plane;   // local ids of vertices on the plane after its last layer
};

/// Per-voxel flags of one voxel plane: bit 0 inside (tsdf < 0), bit 1 observed (weight > 0).
void plane_flags(const Volume& vol, int z, std::vector<uint8_t>& flags) {
  const int n = vol.resolution;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const Voxel& v = vol.at(x, y, z);
      flags[static_cast<size_t>(y) * n + x] = static_cast<uint8_t>((v.tsdf < 0 ? 1 : 0) | (v.weight > 0 ? 2 : 0));
    }
}

/// Marching cubes over the cell layers [z_begin, z_end).
Run march_layers(const Volume& vol, int z_begin, int z_end, const EdgeSlot (&slots)[12]) {
  const int n = vol.resolution;
  const float vs = vol.voxel_size_m();
  const size_t plane_size = static_cast<size_t>(n) * n;
  std::vector<int32_t> lower(plane_size * 2, kNone), upper(plane_size * 2, kNone), zedge(plane_size, kNone);
  std::vector<uint8_t> flags_lo(plane_size), flags_hi(plane_size);
  Run run;
  plane_flags(vol, z_begin, flags_lo);

  for (int z = z_begin; z < z_end; ++z) {
    plane_flags(vol, z + 1, flags_hi);
    for (int y = 0; y + 1 < n; ++y) {
      for (int x = 0; x + 1 < n; ++x) {
        int cube = 0;
        bool observed = true;
        for (int c = 0; c < 8; ++c) {
          const int* o = mc::kCorner[c];
          const std::vector<uint8_t>& fl = o[2] ? flags_hi : flags_lo;
          const uint8_t f = fl[static_cast<size_t>(y + o[1]) * n + (x + o[0])];
          observed = observed && (f & 2);
          cube |= (f & 1) << c;
        }
        if (!observed || mc::kEdgeTable[cube] == 0) continue;

        int32_t ids[12];
        for (int e = 0; e < 12; ++e) {
          if (!(mc::kEdgeTable[cube] & (1 << e))) continue;
          const EdgeSlot& s = slots[e];
          const size_t cell = static_cast<size_t>(y + s.dy) * n + (x + s.dx);
          int32_t& id = s.plane == 2 ? zedge[cell] : (s.plane == 0 ? lower : upper)[cell * 2 + s.axis];
          if (id == kNone) {
            // Vertex where the linear interpolation along the edge crosses zero.
            const int ax = x + s.dx, ay = y + s.dy, az = z + (s.plane == 1 ? 1 : 0);
            const int bx = ax + (s.axis == 0), by = ay + (s.axis == 1), bz = az + (s.axis == 2);
            const float va = vol.at(ax, ay, az).tsdf_float();
            const float vb = vol.at(bx, by, bz).tsdf_float();
            const float t = va / (va - vb);  // signs differ, so va != vb
            Eigen::Vector3f p(static_cast<float>(ax), static_cast<float>(ay), static_cast<float>(az));
            p[s.axis] += t;
            Eigen::Vector3f fallback = Eigen::Vector3f::Zero();
            fallback[s.axis] = va < 0 ? 1.0f : -1.0f;
            id = static_cast<int32_t>(run.vertices.size());
            run.vertices.push_back((p + Eigen::Vector3f::Constant(0.5f)) * vs);
            run.normals.push_back(surface_normal(vol, p, fallback));
          }
          ids[e] = id;
        }
        const int8_t* tri = mc::kTriTable[cube];
        for (int k = 0; tri[k] >= 0; k += 3)
          run.triangles.push_back({static_cast<uint32_t>(ids[tri[k]]), static_cast<uint32_t>(ids[tri[k + 1]]),
                                   static_cast<uint32_t>(ids[tri[k + 2]])});
      }
    }
    if (z == z_begin) run.first_plane = lower;
    std::swap(lower, upper);
    std::fill(upper.begin(), upper.end(), kNone);
    std::fill(zedge.begin(), zedge.end(), kNone);
    std::swap(flags_lo, flags_hi);
  }
  run.last_plane = std::move(lower);
  return run;
}

}  // namespace

Mesh marching_cubes(const Volume& vol) {
  const int n = vol.resolution;
  if (n < 0 || vol.voxels.size() != static_cast<size_t>(n) * n * n)
    throw InputError("marching_cubes: volume of resolution " + std::to_string(n) + " holds " +
                     std::to_string(vol.voxels.size()) + " voxels");
  if (n > 0 && !(vol.size_m > 0 && std::isfinite(vol.size_m)))
    throw InputError("marching_cubes: volume size " + std::to_string(vol.size_m) + " m must be positive");
  Mesh mesh;
  if (n < 2) return mesh;

  EdgeSlot slots[12];
  for (int e = 0; e < 12; ++e) slots[e] = edge_slot(e);

  const int layers = n - 1;
  const int runs = std::clamp(4 * omp_get_max_threads(), 1, layers);
  std::vector<Run> parts(runs);
#pragma omp parallel for schedule(dynamic, 1)
  for (int r = 0; r < runs; ++r) parts[r] = march_layers(vol, layers * r / runs, layers * (r + 1) / runs, slots);

  // Concatenate in layer order; a run's first-plane vertices that the previous run already made
  // are dropped and their triangles point at the earlier copy.
  std::vector<int32_t> prev_last;  // global ids on the plane shared with the next run
  std::vector<uint32_t> remap;
  for (int r = 0; r < runs; ++r) {
    Run& part = parts[r];
    remap.assign(part.vertices.size(), UINT32_MAX);
    if (r > 0) {
      for (size_t s = 0; s < part.first_plane.size(); ++s)
        if (part.first_plane[s] != kNone && prev_last[s] != kNone)
          remap[part.first_plane[s]] = static_cast<uint32_t>(prev_last[s]);
    }
    for (size_t v = 0; v < part.vertices.size(); ++v) {
      if (remap[v] != UINT32_MAX) continue;
      remap[v] = static_cast<uint32_t>(mesh.vertices.size());
      mesh.vertices.push_back(part.vertices[v]);
      mesh.normals.push_back(part.normals[v]);
    }
    for (const auto& t : part.triangles) mesh.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
    prev_last.assign(part.last_plane.size(), kNone);
    for (size_t s = 0; s < part.last_plane.size(); ++s)
      if (part.last_plane[s] != kNone) prev_last[s] = static_cast<int32_t>(remap[part.last_plane[s]]);
    part = Run{};  // free as we go
  }
  return mesh;
}

Mesh transformed(const Mesh& m, const Eigen::Matrix4d& T) {
  const Eigen::Matrix3f R = T.topLeftCorner<3, 3>().cast<float>();
  const Eigen::Vector3f t = T.topRightCorner<3, 1>().cast<float>();
  Mesh out;
  out.triangles = m.triangles;
  out.vertices.reserve(m.vertices.size());
  out.normals.reserve(m.normals.size());
  for (const auto& v : m.vertices) out.vertices.push_back(R * v + t);
  for (const auto& nrm : m.normals) out.normals.push_back(R * nrm);
  return out;
}

}  // namespace hf::eval
