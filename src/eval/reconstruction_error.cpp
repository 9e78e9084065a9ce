// Reconstruction accuracy (|sdf| at the mesh vertices) and completeness (surface samples that
// have a mesh vertex within the threshold), in the style of Handa et al. 2014 (ICL-NUIM).
#include "eval/reconstruction_error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace hf::eval {
namespace {

/// Value at fraction q of the sorted values, linear between order statistics (numpy's default).
double percentile(std::vector<double>& v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

/// Uniform grid of cubic cells `cell` metres wide over the vertices, stored as vertex ids sorted
/// by cell; any point within `cell` of a vertex has it in one of the 27 cells around its own.
class VertexGrid {
 public:
  VertexGrid(const std::vector<Eigen::Vector3f>& pts, double cell) : pts_(pts), cell_(cell) {
    origin_ = pts[0].cast<double>();
    Eigen::Vector3d hi = origin_;
    for (const auto& p : pts) {
      origin_ = origin_.cwiseMin(p.cast<double>());
      hi = hi.cwiseMax(p.cast<double>());
    }
    for (int k = 0; k < 3; ++k) {
      const double cells = std::floor((hi[k] - origin_[k]) / cell_) + 1;
      if (cells > 2e6)
        throw InputError("reconstruction_error: threshold " + std::to_string(cell_) + " m is too small for a mesh " +
                         std::to_string(hi[k] - origin_[k]) + " m wide");
      dims_[k] = static_cast<int64_t>(cells);
    }
    entries_.reserve(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
      int64_t c[3];
      cell_of(pts[i].cast<double>(), c);
      entries_.push_back({key(c), static_cast<uint32_t>(i)});
    }
    std::sort(entries_.begin(), entries_.end());
  }

  /// True if some vertex lies within `cell` of p.
  bool any_within(const Eigen::Vector3f& p) const {
    int64_t c[3];
    cell_of(p.cast<double>(), c);
    const double r2 = cell_ * cell_;
    for (int64_t dz = -1; dz <= 1; ++dz)
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dx = -1; dx <= 1; ++dx) {
          const int64_t n[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
          if (!inside(n)) continue;
          const uint64_t k = key(n);
          auto it = std::lower_bound(entries_.begin(), entries_.end(), Entry{k, 0});
          for (; it != entries_.end() && it->key == k; ++it)
            if ((pts_[it->id] - p).cast<double>().squaredNorm() <= r2) return true;
        }
    return false;
  }

 private:
  struct Entry {
    uint64_t key;
    uint32_t id;
    bool operator<(const Entry& o) const { return key < o.key || (key == o.key && id < o.id); }
  };
  void cell_of(const Eigen::Vector3d& p, int64_t (&c)[3]) const {
    for (int k = 0; k < 3; ++k) {
      // Clamp far-away queries to one cell outside the grid (they match nothing) before the cast.
      const double f = std::clamp(std::floor((p[k] - origin_[k]) / cell_), -2.0, static_cast<double>(dims_[k]) + 1);
      c[k] = static_cast<int64_t>(f);
    }
  }
  bool inside(const int64_t (&c)[3]) const {
    for (int k = 0; k < 3; ++k)
      if (c[k] < 0 || c[k] >= dims_[k]) return false;
    return true;
  }
  uint64_t key(const int64_t (&c)[3]) const {
    return static_cast<uint64_t>(c[0] + dims_[0] * (c[1] + dims_[1] * c[2]));
  }

  const std::vector<Eigen::Vector3f>& pts_;
  double cell_;
  Eigen::Vector3d origin_;
  int64_t dims_[3] = {1, 1, 1};
  std::vector<Entry> entries_;
};

}  // namespace

ReconstructionError reconstruction_error(const Mesh& mesh, const std::function<float(const Eigen::Vector3f&)>& sdf,
                                         const std::vector<Eigen::Vector3f>& surface_samples, double threshold_m) {
  if (!(threshold_m > 0) || !std::isfinite(threshold_m))
    throw InputError("reconstruction_error: threshold " + std::to_string(threshold_m) + " m must be positive");
  if (!sdf) throw InputError("reconstruction_error: no signed distance function given");
  ReconstructionError res;
  res.threshold_m = threshold_m;
  res.vertices = mesh.vertices.size();
  if (mesh.vertices.empty()) return res;
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!mesh.vertices[i].allFinite())
      throw InputError("reconstruction_error: mesh vertex " + std::to_string(i) + " is not finite");

  std::vector<double> abs_sdf(mesh.vertices.size());
  double sum = 0;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const double d = std::abs(static_cast<double>(sdf(mesh.vertices[i])));
    if (!std::isfinite(d))
      throw InputError("reconstruction_error: the sdf is not finite at mesh vertex " + std::to_string(i));
    abs_sdf[i] = d;
    sum += d;
  }
  res.mean_abs_sdf_m = sum / static_cast<double>(abs_sdf.size());
  res.p95_abs_sdf_m = percentile(abs_sdf, 0.95);

  if (surface_samples.empty()) return res;
  for (size_t s = 0; s < surface_samples.size(); ++s)
    if (!surface_samples[s].allFinite())
      throw InputError("reconstruction_error: surface sample " + std::to_string(s) + " is not finite");
  const VertexGrid grid(mesh.vertices, threshold_m);
  int64_t hits = 0;
  const int64_t n = static_cast<int64_t>(surface_samples.size());
#pragma omp parallel for reduction(+ : hits) schedule(static)
  for (int64_t s = 0; s < n; ++s)
    if (grid.any_within(surface_samples[s])) ++hits;
  res.completeness = static_cast<double>(hits) / static_cast<double>(n);
  return res;
}

}  // namespace hf::eval
