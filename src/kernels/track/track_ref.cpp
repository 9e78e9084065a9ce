#include "kernels/camera_math.hpp"
#include "kernels/ref.hpp"
#include "kernels/track/track_math.hpp"

namespace hf::ref {

namespace {

/// The model maps as track_associate reads them: a model pixel without a normal has no data.
struct ModelImages {
  const Image<Vec3f>& vertex;
  const Image<Vec3f>& normal;
  bool lookup(int px, int py, Vec3f& v, Vec3f& n) const {
    n = normal(px, py);
    if (!valid_normal(n)) return false;
    v = vertex(px, py);
    return true;
  }
};

}  // namespace

void track(Image<TrackData>& out, const Image<Vec3f>& vertex, const Image<Vec3f>& normal,
           const Image<Vec3f>& ref_vertex, const Image<Vec3f>& ref_normal, const Pose& pose, const Pose& ref_pose,
           const Intrinsics& ref_K, const TrackParams& p) {
  out.resize(vertex.width, vertex.height);
  const Rigid<float> T = to_rigid(pose);
  const Rigid<float> view = model_view(ref_pose, ref_K);
  const ModelImages model{ref_vertex, ref_normal};
  for (int y = 0; y < vertex.height; ++y) {
    for (int x = 0; x < vertex.width; ++x) {
      TrackData& t = out(x, y);
      t = TrackData{};
      t.result = track_associate(valid_normal(normal(x, y)), vertex(x, y), normal(x, y), T, view, ref_vertex.width,
                                 ref_vertex.height, model, p.dist_threshold_m, p.normal_threshold, t.error, t.J);
    }
  }
}

}  // namespace hf::ref
