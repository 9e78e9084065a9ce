// track and the fused track + reduce of the fast schedule. Rows run in parallel (OpenMP, static
// schedule); every pixel does exactly ref's float operations in ref's order (the same math calls),
// so track's output equals ref bit for bit. The fused kernel writes no per-pixel image: each row
// sums its pixels in double into its own slot, and the rows are added in row order afterwards, so
// the sums do not depend on the thread count and differ from ref's single running sum only by
// double rounding (relative ~1e-15).
#include <string>
#include <vector>

#include "kernels/camera_math.hpp"
#include "kernels/fast.hpp"
#include "kernels/reduce/reduce_math.hpp"
#include "kernels/track/track_math.hpp"

namespace hf::fast {

namespace {

/// What stays fixed over one call: the pose estimate, the model camera, the thresholds.
struct TrackFrame {
  Rigid<float> T;     ///< current camera to world
  Rigid<float> view;  ///< world to the model camera's (u z, v z, z)
  const Vec3f* ref_vertex;
  const Vec3f* ref_normal;
  int ref_w, ref_h;
  float dist, normal_thr;
};

TrackFrame make_frame(const Image<Vec3f>& vertex, const Image<Vec3f>& normal, const Image<Vec3f>& ref_vertex,
                      const Image<Vec3f>& ref_normal, const Pose& pose, const Pose& ref_pose,
                      const Intrinsics& ref_K, const TrackParams& p, const char* kernel) {
  auto size = [](const Image<Vec3f>& i) { return std::to_string(i.width) + "x" + std::to_string(i.height); };
  if (normal.width != vertex.width || normal.height != vertex.height || normal.size() != vertex.size() ||
      vertex.size() != static_cast<size_t>(vertex.width) * static_cast<size_t>(vertex.height))
    throw InputError(std::string(kernel) + ": normal map is " + size(normal) + ", vertex map " + size(vertex));
  if (ref_normal.width != ref_vertex.width || ref_normal.height != ref_vertex.height ||
      ref_normal.size() != ref_vertex.size() ||
      ref_vertex.size() != static_cast<size_t>(ref_vertex.width) * static_cast<size_t>(ref_vertex.height))
    throw InputError(std::string(kernel) + ": model normal map is " + size(ref_normal) + ", model vertex map " +
                     size(ref_vertex));
  return {to_rigid(pose),    model_view(ref_pose, ref_K), ref_vertex.data.data(), ref_normal.data.data(),
          ref_vertex.width,  ref_vertex.height,           p.dist_threshold_m,     p.normal_threshold};
}

/// One pixel's association, the same calls in the same order as ref::track. Fills error and J
/// on an inlier only.
inline int track_pixel(const TrackFrame& f, const Vec3f& v, const Vec3f& n, float& error, float (&J)[6]) {
  if (!valid_normal(n)) return kTrackNoInput;
  const Vec3f p_world = transform(f.T, v);
  int px, py;
  if (!track_project(f.view, p_world, f.ref_w, f.ref_h, px, py)) return kTrackOutsideImage;
  const size_t i = static_cast<size_t>(py) * f.ref_w + px;
  const Vec3f ref_n = f.ref_normal[i];
  if (!valid_normal(ref_n)) return kTrackNoModel;
  return track_residual(p_world, rotate(f.T, n), f.ref_vertex[i], ref_n, f.dist, f.normal_thr, error, J);
}

/// 32 partial sums per row, owned by the calling thread and grown only when a taller image comes.
double* row_sums(int rows) {
  static thread_local std::vector<double> buf;
  if (buf.size() < 32 * static_cast<size_t>(rows)) buf.resize(32 * static_cast<size_t>(rows));
  return buf.data();
}

}  // namespace

void track(Image<TrackData>& out, const Image<Vec3f>& vertex, const Image<Vec3f>& normal,
           const Image<Vec3f>& ref_vertex, const Image<Vec3f>& ref_normal, const Pose& pose, const Pose& ref_pose,
           const Intrinsics& ref_K, const TrackParams& p) {
  const TrackFrame f = make_frame(vertex, normal, ref_vertex, ref_normal, pose, ref_pose, ref_K, p, "track");
  out.resize(vertex.width, vertex.height);
  const int w = vertex.width, h = vertex.height;
#pragma omp parallel for schedule(static)
  for (int y = 0; y < h; ++y) {
    const Vec3f* v = &vertex.data[static_cast<size_t>(y) * w];
    const Vec3f* n = &normal.data[static_cast<size_t>(y) * w];
    TrackData* t = &out.data[static_cast<size_t>(y) * w];
    for (int x = 0; x < w; ++x) {
      TrackData d{};
      d.result = track_pixel(f, v[x], n[x], d.error, d.J);
      t[x] = d;
    }
  }
}

void track_reduce(ReduceSums& out, const Image<Vec3f>& vertex, const Image<Vec3f>& normal,
                  const Image<Vec3f>& ref_vertex, const Image<Vec3f>& ref_normal, const Pose& pose,
                  const Pose& ref_pose, const Intrinsics& ref_K, const TrackParams& p) {
  const TrackFrame f = make_frame(vertex, normal, ref_vertex, ref_normal, pose, ref_pose, ref_K, p, "track_reduce");
  const int w = vertex.width, h = vertex.height;
  double* rows = row_sums(h);
#pragma omp parallel for schedule(static)
  for (int y = 0; y < h; ++y) {
    const Vec3f* v = &vertex.data[static_cast<size_t>(y) * w];
    const Vec3f* n = &normal.data[static_cast<size_t>(y) * w];
    double s[32] = {};
    for (int x = 0; x < w; ++x) {
      float e = 0, J[6] = {};
      const int code = track_pixel(f, v[x], n[x], e, J);
      reduce_accumulate(s, code, e, J);
    }
    for (int k = 0; k < 32; ++k) rows[32 * static_cast<size_t>(y) + k] = s[k];
  }
  double s[32];
  reduce_combine(s, rows, h);
  for (int k = 0; k < 32; ++k) out.v[k] = s[k];
}

}  // namespace hf::fast
