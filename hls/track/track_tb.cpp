// Vitis testbench of track_top (csim_design / cosim_design): a tilted plane seen by a model camera
// at the origin (the model maps, world frame) and by a current camera 2 cm away (its vertex and
// normal maps, camera frame), with holes. The top's results are checked against the same
// track_math.hpp functions in float: result codes, and the mean relative error of e and J over
// inliers within 0.1 %.
#include <cmath>
#include <cstdio>
#include <vector>

#include "kernels/track/track_top.hpp"
#include "kernels/track/track_math.hpp"

namespace {

const int kCols = 160, kRows = 120;
const float kFx = 120.0f, kFy = 120.0f, kCx = 79.5f, kCy = 59.5f;

/// Vertex and normal of the plane n . p = d seen through pixel (x, y) of a camera at `origin`
/// (identity rotation); the normal faces the camera. Every 17th pixel is a hole.
/// The model maps in float, as the reference chain reads them.
struct FloatModel {
  const std::vector<hf::hw::TrackInWord>& maps;
  bool lookup(int px, int py, hf::Vec3f& v, hf::Vec3f& n) const {
    const hf::hw::TrackInWord& m = maps[py * kCols + px];
    if (m.normal.x == hf::hw::kTrackInvalidNormal) return false;
    v = m.vertex;
    n = m.normal;
    return true;
  }
};

hf::hw::TrackInWord pixel(int x, int y, const float (&origin)[3]) {
  const float n[3] = {0.1f, -0.2f, -0.97467943f};  // unit
  const float d = -2.5f - (n[0] * origin[0] + n[1] * origin[1] + n[2] * origin[2]);
  const float r[3] = {(x - kCx) / kFx, (y - kCy) / kFy, 1.0f};
  const float t = d / (n[0] * r[0] + n[1] * r[1] + n[2] * r[2]);
  hf::hw::TrackInWord w;
  w.vertex = {t * r[0], t * r[1], t * r[2]};
  w.normal = {n[0], n[1], n[2]};
  if ((x * 7 + y * 13) % 17 == 0) w.normal.x = hf::hw::kTrackInvalidNormal;
  return w;
}

}  // namespace

int main() {
  using namespace hf::hw;
  const float model_origin[3] = {0, 0, 0}, cam_origin[3] = {0.02f, -0.01f, 0.015f};
  std::vector<TrackInWord> in(kRows * kCols), ref(kRows * kCols);
  std::vector<TrackWord> out(kRows * kCols);
  for (int y = 0; y < kRows; ++y)
    for (int x = 0; x < kCols; ++x) {
      ref[y * kCols + x] = pixel(x, y, model_origin);  // model camera at the origin: world = camera
      in[y * kCols + x] = pixel(x, y, cam_origin);     // camera frame of the current camera
    }
  TrackHwParams p;
  p.rows = p.ref_rows = kRows;
  p.cols = p.ref_cols = kCols;
  p.dy = kTrackDefaultDy;
  const float pose[12] = {1, 0, 0, cam_origin[0], 0, 1, 0, cam_origin[1], 0, 0, 1, cam_origin[2]};
  const float view[12] = {kFx, 0, kCx, 0, 0, kFy, kCy, 0, 0, 0, 1, 0};
  for (int i = 0; i < 12; ++i) {
    p.pose[i] = pose[i];
    p.view[i] = view[i];
  }
  p.dist_threshold_m = 0.1f;
  p.normal_threshold = 0.8f;
  unsigned lookups = 0, misses = 0;
  track_top(in.data(), ref.data(), out.data(), p, &lookups, &misses);

  hf::Rigid<float> T, V;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      T.r[i][j] = pose[4 * i + j];
      V.r[i][j] = view[4 * i + j];
    }
    T.t[i] = pose[4 * i + 3];
    V.t[i] = view[4 * i + 3];
  }
  const FloatModel model = {ref};
  double sum_rel = 0;
  int n = 0, inliers = 0, mismatches = 0;
  for (int i = 0; i < kRows * kCols; ++i) {
    float e = 0, J[6] = {0, 0, 0, 0, 0, 0};
    const int code = hf::track_associate(in[i].normal.x != kTrackInvalidNormal, in[i].vertex, in[i].normal, T, V,
                                         kCols, kRows, model, 0.1f, 0.8f, e, J);
    if (code != out[i].result) {
      ++mismatches;
      continue;
    }
    if (code != hf::kTrackInlier) continue;
    ++inliers;
    const float got[7] = {out[i].error, out[i].J[0], out[i].J[1], out[i].J[2], out[i].J[3], out[i].J[4], out[i].J[5]};
    const float want[7] = {e, J[0], J[1], J[2], J[3], J[4], J[5]};
    for (int k = 0; k < 7; ++k) {
      if (std::fabs(want[k]) < 1e-6f) continue;  // float rounding, not data (kernel_compare_tracking.cpp)
      sum_rel += std::fabs(got[k] - want[k]) / std::fabs(want[k]);
      ++n;
    }
  }
  const double mean_pct = n ? 100.0 * sum_rel / n : 100.0;
  std::printf("track_tb: %d inliers, mean rel error %.5f %%, %d result mismatches, %u lookups, %u misses\n", inliers,
              mean_pct, mismatches, lookups, misses);
  return inliers > kRows * kCols / 2 && mean_pct <= 0.1 && mismatches <= kRows * kCols / 1000 && misses == 0 ? 0 : 1;
}
