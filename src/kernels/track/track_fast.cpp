// track and the fused track + reduce of the fast schedule. Rows run in parallel (OpenMP); every
// pixel does exactly ref's float operations in ref's order (the same math calls), so track's output
// equals ref's bit for bit. The fused kernel writes no per-pixel image: each row packs its inliers
// and sums them in double, two pixels per SIMD step (reduce_rows.hpp), into the row's own slot; the
// rows are then added in row order. The sums are therefore the same for any thread count or
// schedule, and differ from ref's single running double sum only by rounding (measured ~1e-13
// relative). The association itself stays scalar: a 4-lane SSE2 version measured no faster (the
// 24 broadcast pose coefficients and the AoS transposes spill the 16 registers).
#include <string>

#include "kernels/camera_math.hpp"
#include "kernels/fast.hpp"
#include "kernels/reduce/reduce_math.hpp"
#include "kernels/reduce/reduce_rows.hpp"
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
  if (vertex.width < 0 || vertex.height < 0 || ref_vertex.width < 0 || ref_vertex.height < 0)
    throw InputError(std::string(kernel) + ": negative image size (vertex map " + size(vertex) + ", model " +
                     size(ref_vertex) + ")");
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

/// The model maps by pointer, as track_associate reads them (a pixel without a normal has no data).
struct ModelMaps {
  const Vec3f* vertex;
  const Vec3f* normal;
  int width;
  [[gnu::always_inline]] bool lookup(int px, int py, Vec3f& v, Vec3f& n) const {
    const size_t i = static_cast<size_t>(py) * width + px;
    n = normal[i];
    if (!valid_normal(n)) return false;
    v = vertex[i];
    return true;
  }
};

/// One pixel's association: ref's chain (track_associate) with ref's arguments. Fills error and J
/// on an inlier only. Always inlined: as a call it costs 60 % (measured 13 vs 8 ns per pixel).
[[gnu::always_inline]] inline int track_pixel(const TrackFrame& f, const Vec3f& v, const Vec3f& n, float& error,
                                              float (&J)[6]) {
  const ModelMaps model{f.ref_vertex, f.ref_normal, f.ref_w};
  return track_associate(valid_normal(n), v, n, f.T, f.view, f.ref_w, f.ref_h, model, f.dist, f.normal_thr, error, J);
}

}  // namespace

void track(Image<TrackData>& out, const Image<Vec3f>& vertex, const Image<Vec3f>& normal,
           const Image<Vec3f>& ref_vertex, const Image<Vec3f>& ref_normal, const Pose& pose, const Pose& ref_pose,
           const Intrinsics& ref_K, const TrackParams& p) {
  const TrackFrame f = make_frame(vertex, normal, ref_vertex, ref_normal, pose, ref_pose, ref_K, p, "track");
  out.resize(vertex.width, vertex.height);
  const int w = vertex.width, h = vertex.height;
  // Pixels are independent, so the schedule cannot change the output; dynamic keeps both threads
  // busy when another process takes one of the two cores for a while.
#pragma omp parallel for schedule(dynamic, 8)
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
  double* rows = fast_detail::thread_row_sums(h);
  // Each row's sums land in its own slot, so any schedule gives the same result; dynamic lets a
  // thread that was descheduled by another process fall behind without stalling the other.
#pragma omp parallel for schedule(dynamic, 8)
  for (int y = 0; y < h; ++y) {
    const Vec3f* v = &vertex.data[static_cast<size_t>(y) * w];
    const Vec3f* n = &normal.data[static_cast<size_t>(y) * w];
    fast_detail::RowSums r = fast_detail::begin_row(w);
    for (int x = 0; x < w; ++x) {
      float e, J[6];
      const int code = track_pixel(f, v[x], n[x], e, J);
      if (code == kTrackInlier) r.add_inlier(e, J);
      else r.add_failure(code);
    }
    r.finish(&rows[32 * static_cast<size_t>(y)]);
  }
  double s[32];
  reduce_combine(s, rows, h);
  for (int k = 0; k < 32; ++k) out.v[k] = s[k];
}

}  // namespace hf::fast
