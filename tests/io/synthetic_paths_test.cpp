// The second room layout and the generated camera path families (issue 11): every family runs
// in both rooms, keeps clear of every surface, moves like a hand-held camera, and its frames see
// what the family is for (far walls beyond 4 m, a wall at about a metre, grazing incidence).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "io/synthetic/scene_impl.hpp"
#include "io/synthetic/synthetic.hpp"

namespace hf::io {
namespace {

const SceneLayout kLayouts[] = {SceneLayout::living_room, SceneLayout::office};

TEST(SyntheticPaths, EveryFamilyKeepsClearOfEverySurfaceInBothRooms) {
  for (SceneLayout layout : kLayouts) {
    const SyntheticScene scene(layout);
    for (const std::string& family : camera_path_families()) {
      const Trajectory t = camera_path(family, scene, 300, 30.0);
      ASSERT_EQ(t.size(), 300u);
      for (size_t i = 0; i < t.size(); ++i) {
        const Eigen::Vector3f c = t[i].pose.topRightCorner<3, 1>().cast<float>();
        EXPECT_GT(scene.sdf(c), 0.45f) << scene_layout_name(layout) << " " << family << " frame " << i;
        const Eigen::Matrix3d R = t[i].pose.topLeftCorner<3, 3>();
        EXPECT_TRUE((R.transpose() * R).isIdentity(1e-6));
        EXPECT_NEAR(R.determinant(), 1.0, 1e-6);
        EXPECT_DOUBLE_EQ(t[i].timestamp_s, i / 30.0);
        if (i == 0) continue;
        const Eigen::Matrix4d step = t[i - 1].pose.inverse() * t[i].pose;
        const Eigen::Vector3d dt = step.topRightCorner<3, 1>();
        EXPECT_LT(dt.norm(), 0.03) << family << " frame " << i;  // lr2: at most 31 mm
        const double angle = Eigen::AngleAxisd(Eigen::Matrix3d(step.topLeftCorner<3, 3>())).angle();
        EXPECT_LT(angle, 1.0 * M_PI / 180.0) << family << " frame " << i;
      }
    }
  }
}

TEST(SyntheticPaths, LayoutsDiffer) {
  const SyntheticScene living(SceneLayout::living_room), office(SceneLayout::office);
  EXPECT_FALSE(living.room_box().isApprox(office.room_box()));
  EXPECT_GT(office.room_box().sizes().x(), living.room_box().sizes().x());
  EXPECT_EQ(parse_scene_layout("office"), SceneLayout::office);
  EXPECT_STREQ(scene_layout_name(SceneLayout::living_room), "living_room");
  EXPECT_THROW(parse_scene_layout("kitchen"), InputError);
  EXPECT_THROW(camera_path("orbit", living, 10, 30.0), InputError);
  // Points inside the office's furniture and free space have the right sign.
  EXPECT_LT(office.sdf(Eigen::Vector3f(1.2f, 0.0f, 0.6f)), 0.0f) << "inside the column";
  EXPECT_GT(office.sdf(Eigen::Vector3f(1.8f, -0.3f, -1.2f)), 0.3f) << "free space";
}

/// Depth statistics of one exact frame: fraction of valid pixels beyond `far_m`, and the
/// median depth.
struct FrameDepths {
  double beyond = 0, median_m = 0;
};
FrameDepths depths(const DepthFrame& f, float far_m) {
  std::vector<float> d;
  int beyond = 0;
  for (uint16_t v : f.depth.data) {
    if (v == 0) continue;
    d.push_back(v / f.units_per_metre);
    beyond += d.back() > far_m;
  }
  if (d.empty()) return {};
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return {static_cast<double>(beyond) / d.size(), d[d.size() / 2]};
}

TEST(SyntheticPaths, FramesSeeWhatTheFamilyIsFor) {
  for (SceneLayout layout : kLayouts) {
    for (const std::string& family : camera_path_families()) {
      SyntheticOptions o;
      o.scene = layout;
      o.path = family;
      o.path_frames = 120;
      o.width = 160, o.height = 120;
      o.camera = Intrinsics{120.3f, 120.0f, 79.5f, 59.5f};
      o.noise.enabled = false;
      o.noise.max_range_m = 8.0f;
      SyntheticDataset ds(o);
      ASSERT_EQ(ds.size(), 120u);
      EXPECT_EQ(ds.info().path, std::string("synthetic ") + scene_layout_name(layout) + " path " + family);
      // Mid-path for the walls; near the start for across, whose diagonal is longest at the ends.
      const FrameDepths d = depths(ds.frame(family == "across" ? 15 : 60), 4.0f);
      const std::string what = std::string(scene_layout_name(layout)) + " " + family;
      if (family == "across") {
        EXPECT_GT(d.beyond, 0.15) << what << ": views across the room reach past 4 m";
      } else if (family == "closeup") {
        EXPECT_LT(d.median_m, 1.3) << what << ": a wall at about a metre";
      } else if (family == "grazing") {
        EXPECT_LT(d.median_m, 3.0) << what;
      }
    }
  }
}

TEST(SyntheticPaths, SuggestedInitPoseCentresTheRoomInAnEightMetreVolume) {
  for (SceneLayout layout : kLayouts) {
    for (const std::string& family : camera_path_families()) {
      SyntheticOptions o;
      o.scene = layout;
      o.path = family;
      o.path_frames = 2;
      SyntheticDataset ds(o);
      ASSERT_TRUE(ds.info().suggested_init_pose.has_value());
      // The volume is the first camera's frame shifted by 8 m * fractions; the room box, seen
      // from there, is centred in it (its rotated bounding box may be wider than 8 m).
      const Eigen::Matrix4d world_to_cam = ds.info().ground_truth[0].pose.inverse();
      const Eigen::AlignedBox3f box = ds.scene().room_box();
      Eigen::AlignedBox3d seen;
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner = box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)).cast<double>();
        seen.extend((world_to_cam * corner.homogeneous()).head<3>());
      }
      const Eigen::Vector3d centre = seen.center() + 8.0 * ds.info().suggested_init_pose->cast<double>();
      EXPECT_TRUE(centre.isApprox(Eigen::Vector3d::Constant(4.0), 1e-4)) << family << ": " << centre.transpose();
    }
  }
}

}  // namespace
}  // namespace hf::io
