// SyntheticDataset as a Dataset: its info, ground truth and timestamps, the suggested initial
// pose, bad options and paths, and where it finds the ICL-NUIM trajectory by default.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "io/synthetic/scene_impl.hpp"
#include "io/synthetic/shared_file_search.hpp"
#include "io/synthetic/synthetic.hpp"
#include "synthetic_test_util.hpp"

namespace hf::io {
namespace {

using test::kTrajectory;

SyntheticOptions small_options() {
  SyntheticOptions o;
  o.trajectory_path = kTrajectory;
  o.width = 160;
  o.height = 120;
  o.camera = o.camera.scaled(4.0f);
  return o;
}

/// Sets an environment variable for one scope and restores it after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) setenv(name, value, 1);
    else unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_) setenv(name_, old_->c_str(), 1);
    else unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SyntheticDataset, InfoDescribesTheRenderedSequence) {
  SyntheticOptions o;
  o.trajectory_path = kTrajectory;
  SyntheticDataset ds(o);
  const DatasetInfo& info = ds.info();
  EXPECT_EQ(info.kind, "synthetic");
  EXPECT_EQ(info.path, kTrajectory);
  EXPECT_EQ(info.width, 640);
  EXPECT_EQ(info.height, 480);
  EXPECT_FLOAT_EQ(info.camera.fx, 481.2f);
  EXPECT_FLOAT_EQ(info.camera.fy, 480.0f);
  EXPECT_FLOAT_EQ(info.camera.cx, 319.5f);
  EXPECT_FLOAT_EQ(info.camera.cy, 239.5f);
  EXPECT_FLOAT_EQ(info.units_per_metre, 5000.0f);
  ASSERT_EQ(ds.size(), 880u);
  ASSERT_EQ(info.ground_truth.size(), 880u);
  for (size_t i : {0u, 1u, 29u, 30u, 879u}) EXPECT_DOUBLE_EQ(info.ground_truth[i].timestamp_s, i / 30.0);
  // The file's first pose: identity rotation at (0, 0, -2.25).
  const Eigen::Matrix4d& p0 = info.ground_truth[0].pose;
  EXPECT_TRUE((p0.topLeftCorner<3, 3>().isIdentity(1e-9)));
  EXPECT_NEAR(p0(2, 3), -2.25, 1e-9);
  ASSERT_TRUE(info.suggested_init_pose.has_value());
  EXPECT_TRUE(info.suggested_init_pose->isApprox(Eigen::Vector3f(0.5f, 0.5f, 0.15f)));
}

TEST(SyntheticDataset, SuggestedInitPoseKeepsTheRoomInsideTheDefaultVolume) {
  SyntheticDataset ds(small_options());
  const float volume_m = 8.0f;
  // The first pose is placed at volume_m * fractions with identity rotation; the trajectory's
  // first rotation is the identity, so volume = world - p0 + volume_m * fractions.
  const Eigen::Vector3f offset =
      volume_m * *ds.info().suggested_init_pose - ds.info().ground_truth[0].pose.topRightCorner<3, 1>().cast<float>();
  const synth::Room& room = ds.scene().impl().room;
  std::vector<Eigen::Vector3f> extremes = {room.lo, room.hi};
  for (const synth::Recess& r : room.recesses) extremes.insert(extremes.end(), {r.lo, r.hi});
  for (const Eigen::Vector3f& p : extremes) {
    const Eigen::Vector3f v = p + offset;
    EXPECT_GT(v.minCoeff(), 0.3f) << "room corner " << p.transpose() << " -> volume " << v.transpose();
    EXPECT_LT(v.maxCoeff(), volume_m - 0.3f) << "room corner " << p.transpose() << " -> volume " << v.transpose();
  }
}

TEST(SyntheticDataset, FramesCarryTimestampAndUnits) {
  SyntheticDataset ds(small_options());
  const DepthFrame f = ds.frame(45);
  EXPECT_DOUBLE_EQ(f.timestamp_s, 1.5);
  EXPECT_FLOAT_EQ(f.units_per_metre, 5000.0f);
  EXPECT_EQ(f.depth.width, 160);
  EXPECT_EQ(f.depth.height, 120);
  size_t valid = 0;
  for (uint16_t d : f.depth.data) valid += d != 0;
  EXPECT_GT(valid, f.depth.size() / 2);
}

TEST(SyntheticDataset, FrameIndexOutOfRangeNamesThePath) {
  SyntheticDataset ds(small_options());
  const std::string msg = error_of([&] { ds.frame(880); });
  EXPECT_NE(msg.find(kTrajectory), std::string::npos) << msg;
  EXPECT_NE(msg.find("880"), std::string::npos) << msg;
}

TEST(SyntheticDataset, BadOptionsAreInputErrors) {
  auto msg_with = [](auto change) {
    SyntheticOptions o = small_options();
    change(o);
    return error_of([&] { SyntheticDataset ds(o); });
  };
  const std::string size = msg_with([](SyntheticOptions& o) { o.width = 0; });
  EXPECT_NE(size.find("image size"), std::string::npos) << size;
  EXPECT_NE(size.find(kTrajectory), std::string::npos) << size;
  EXPECT_NE(msg_with([](SyntheticOptions& o) { o.noise.max_range_m = 20.0f; }).find("max_range_m"), std::string::npos);
  EXPECT_NE(msg_with([](SyntheticOptions& o) { o.noise.dropout_prob = 2.0f; }).find("dropout_prob"), std::string::npos);
  EXPECT_NE(msg_with([](SyntheticOptions& o) { o.camera.fx = 0.0f; }).find("intrinsics"), std::string::npos);
  EXPECT_NE(msg_with([](SyntheticOptions& o) { o.fps = 0.0; }).find("fps"), std::string::npos);
  EXPECT_NE(msg_with([](SyntheticOptions& o) { o.noise.min_range_m = 5.0f; }).find("range"), std::string::npos);
}

TEST(SyntheticDataset, MissingTrajectoryNamesTheFile) {
  SyntheticOptions o = small_options();
  o.trajectory_path = "/nonexistent/dir/lr2.freiburg";
  const std::string msg = error_of([&] { SyntheticDataset ds(o); });
  EXPECT_NE(msg.find("/nonexistent/dir/lr2.freiburg"), std::string::npos) << msg;
}

TEST(SyntheticDataset, DefaultTrajectoryComesFromHfSharedDir) {
  ScopedEnv env("HF_SHARED_DIR", HF_SHARED_DIR);
  EXPECT_EQ(default_trajectory_path(), kTrajectory);
  // An empty path in the options means the default.
  SyntheticOptions o = small_options();
  o.trajectory_path.clear();
  SyntheticDataset ds(o);
  EXPECT_EQ(ds.info().path, kTrajectory);
  EXPECT_EQ(ds.size(), 880u);
}

TEST(SyntheticDataset, DefaultTrajectoryIsFoundBesideTheExecutable) {
  // Without HF_SHARED_DIR the search walks up from the working directory and the executable
  // (build*/bin/ in the repository, whose parent holds shared/).
  ScopedEnv env("HF_SHARED_DIR", nullptr);
  const std::string path = default_trajectory_path();
  EXPECT_TRUE(std::filesystem::is_regular_file(path)) << path;
  EXPECT_EQ(std::filesystem::path(path).filename(), "icl_nuim_lr2.gt.freiburg");
  const std::vector<std::string> dirs = synth::shared_dir_candidates();
  EXPECT_GE(dirs.size(), 6u);
}

TEST(SyntheticDataset, SearchFailureListsWhereItLooked) {
  const std::string msg =
      error_of([] { synth::find_in_dirs("data/none.freiburg", {"/nonexistent/a", "/nonexistent/b/shared"}); });
  EXPECT_NE(msg.find("data/none.freiburg"), std::string::npos) << msg;
  EXPECT_NE(msg.find("/nonexistent/a/data/none.freiburg"), std::string::npos) << msg;
  EXPECT_NE(msg.find("/nonexistent/b/shared/data/none.freiburg"), std::string::npos) << msg;
  EXPECT_NE(msg.find("HF_SHARED_DIR"), std::string::npos) << msg;
}

}  // namespace
}  // namespace hf::io
