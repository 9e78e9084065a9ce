#include "kernels/camera_math.hpp"
#include "kernels/ref.hpp"
#include "kernels/track/track_math.hpp"

namespace hf::ref {

void track(Image<TrackData>& out, const Image<Vec3f>& vertex, const Image<Vec3f>& normal,
           const Image<Vec3f>& ref_vertex, const Image<Vec3f>& ref_normal, const Pose& pose, const Pose& ref_pose,
           const Intrinsics& ref_K, const TrackParams& p) {
  out.resize(vertex.width, vertex.height);
  const Rigid<float> T = to_rigid(pose);
  const Rigid<float> view = model_view(ref_pose, ref_K);
  for (int y = 0; y < vertex.height; ++y) {
    for (int x = 0; x < vertex.width; ++x) {
      TrackData& t = out(x, y);
      t = TrackData{};
      if (!valid_normal(normal(x, y))) {
        t.result = kTrackNoInput;
        continue;
      }
      const Vec3f p_world = transform(T, vertex(x, y));
      int px, py;
      if (!track_project(view, p_world, ref_vertex.width, ref_vertex.height, px, py)) {
        t.result = kTrackOutsideImage;
        continue;
      }
      if (!valid_normal(ref_normal(px, py))) {
        t.result = kTrackNoModel;
        continue;
      }
      t.result = track_residual(p_world, rotate(T, normal(x, y)), ref_vertex(px, py), ref_normal(px, py),
                                p.dist_threshold_m, p.normal_threshold, t.error, t.J);
    }
  }
}

}  // namespace hf::ref
