// 7-Scenes-style folders written by the test, read back; bad pose files and layouts are named.
#include "io/io_test_util.hpp"
#include "io/png.hpp"

namespace hf::io::test {
namespace {

constexpr int kW = 32, kH = 24;

std::string frame_name(int i, const char* suffix) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "frame-%06d.%s", i, suffix);
  return buf;
}

Eigen::Matrix4d test_pose(int i) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.2 * i, Eigen::Vector3d::UnitY()).toRotationMatrix();
  m.topRightCorner<3, 1>() = Eigen::Vector3d(0.1 * i, 0.25, -1.5);
  return m;
}

void write_pose(const fs::path& file, const Eigen::Matrix4d& m) {
  std::ostringstream s;
  s.precision(17);
  for (int r = 0; r < 4; ++r) s << m(r, 0) << "\t" << m(r, 1) << "  " << m(r, 2) << " " << m(r, 3) << " \n";
  write_text(file, s.str());
}

/// Frames `indices` with a 65535 (no data) pixel each, and their poses.
void make_seven_scenes(const fs::path& dir, const std::vector<int>& indices) {
  fs::create_directories(dir);
  for (int i : indices) {
    Image<uint16_t> d = random_depth(kW, kH, static_cast<uint32_t>(i), 1, 65534);
    d(3, 2) = 65535;
    write_png_u16((dir / frame_name(i, "depth.png")).string(), d);
    write_png_rgb8((dir / frame_name(i, "color.png")).string(), Image<Rgb8>(kW, kH));
    write_pose(dir / frame_name(i, "pose.txt"), test_pose(i));
  }
}

TEST(SevenScenes, ReadsFramesPosesAndDefaults) {
  TempDir dir("7s");
  const fs::path seq = dir.path() / "seq-01";
  make_seven_scenes(seq, {0, 1, 2, 5});
  auto ds = open_dataset(seq.string());
  const DatasetInfo& info = ds->info();
  EXPECT_EQ(info.kind, "7scenes");
  EXPECT_EQ(info.width, kW);
  EXPECT_EQ(info.height, kH);
  EXPECT_EQ(info.units_per_metre, 1000.0f);
  EXPECT_EQ(info.camera.fx, 585.0f);
  EXPECT_EQ(info.camera.cx, 320.0f);
  EXPECT_EQ(info.camera.cy, 240.0f);
  ASSERT_EQ(ds->size(), 4u);
  ASSERT_EQ(info.ground_truth.size(), 4u);
  const int idx[4] = {0, 1, 2, 5};
  for (size_t k = 0; k < 4; ++k) {
    const DepthFrame f = ds->frame(k);
    EXPECT_DOUBLE_EQ(f.timestamp_s, idx[k] / 30.0);
    EXPECT_EQ(f.units_per_metre, 1000.0f);
    Image<uint16_t> want = random_depth(kW, kH, static_cast<uint32_t>(idx[k]), 1, 65534);
    want(3, 2) = 0;  // 65535 means no data
    EXPECT_EQ(f.depth.data, want.data) << k;
    EXPECT_DOUBLE_EQ(info.ground_truth[k].timestamp_s, idx[k] / 30.0);
    EXPECT_TRUE(info.ground_truth[k].pose.isApprox(test_pose(idx[k]), 1e-12)) << k;
  }
}

TEST(SevenScenes, IntrinsicsFileHereOrOneLevelUp) {
  TempDir dir("7s");
  const fs::path seq = dir.path() / "scene" / "seq-01";
  make_seven_scenes(seq, {0});
  write_text(dir.path() / "scene" / "camera-intrinsics.txt", "585.5 0 320.25\n0 586 240.75\n0 0 1\n");
  EXPECT_EQ(open_dataset(seq.string())->info().camera.fx, 585.5f);
  write_text(seq / "camera-intrinsics.txt", "500 0 10\n0 501 11\n0 0 1\n");
  const Intrinsics k = open_dataset(seq.string())->info().camera;
  EXPECT_EQ(k.fx, 500.0f);
  EXPECT_EQ(k.fy, 501.0f);
  EXPECT_EQ(k.cx, 10.0f);
  EXPECT_EQ(k.cy, 11.0f);
  write_text(seq / "camera-intrinsics.txt", "500 0 10\n0 501 11\n");
  EXPECT_TRUE(fails_naming([&] { open_dataset(seq.string()); }, {(seq / "camera-intrinsics.txt").string(), "3x3"}));
  write_text(seq / "camera-intrinsics.txt", "500 0 10\n0 501 11\n0 0 2\n");
  EXPECT_TRUE(fails_naming([&] { open_dataset(seq.string()); }, {(seq / "camera-intrinsics.txt").string(), "fx 0 cx"}));
}

TEST(SevenScenes, SceneFolderOfSequencesAsksForOne) {
  TempDir dir("7s");
  make_seven_scenes(dir.path() / "seq-02", {0});
  make_seven_scenes(dir.path() / "seq-01", {0});
  EXPECT_TRUE(fails_naming([&] { open_dataset(dir.str()); }, {dir.str(), "seq-01, seq-02", "pass one"}));
}

TEST(SevenScenes, LostPosesHaveNoGroundTruthButMissingOnesAreNamed) {
  TempDir dir("7s");
  make_seven_scenes(dir.path(), {0, 1, 2});
  write_text(dir.path() / frame_name(1, "pose.txt"),
             "-inf -inf -inf -inf\n-inf -inf -inf -inf\n-inf -inf -inf -inf\n-inf -inf -inf -inf\n");
  auto ds = open_dataset(dir.str());
  ASSERT_EQ(ds->info().ground_truth.size(), 2u);
  EXPECT_DOUBLE_EQ(ds->info().ground_truth[1].timestamp_s, 2 / 30.0);

  fs::remove(dir.path() / frame_name(2, "pose.txt"));
  EXPECT_TRUE(fails_naming([&] { open_dataset(dir.str()); },
                           {(dir.path() / frame_name(2, "pose.txt")).string(), "no such file"}));

  for (int i : {0, 1}) fs::remove(dir.path() / frame_name(i, "pose.txt"));
  EXPECT_TRUE(open_dataset(dir.str())->info().ground_truth.empty());  // none at all is fine
}

TEST(SevenScenes, MalformedPoseFilesAreNamed) {
  TempDir dir("7s");
  make_seven_scenes(dir.path(), {0, 1});
  const std::string pose = (dir.path() / frame_name(1, "pose.txt")).string();
  write_text(pose, "1 0 0 0\n0 1 0\n0 0 1 0\n0 0 0 1\n");
  EXPECT_TRUE(fails_naming([&] { open_dataset(dir.str()); }, {pose + ":2:", "expected 4 numbers"}));
  write_text(pose, "1 0 0 0\n0 1 0 0\n0 0 1 0\n");
  EXPECT_TRUE(fails_naming([&] { open_dataset(dir.str()); }, {pose, "4 rows"}));
  write_text(pose, "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 1 1\n");
  EXPECT_TRUE(fails_naming([&] { open_dataset(dir.str()); }, {pose, "0 0 0 1"}));
  write_text(pose, "1 0 0 0\n0 1 0 0\n0 0 1 x\n0 0 0 1\n");
  EXPECT_TRUE(fails_naming([&] { open_dataset(dir.str()); }, {pose + ":3:", "'x' is not a number"}));
}

TEST(SevenScenes, FrameOfAnotherSizeIsNamed) {
  TempDir dir("7s");
  make_seven_scenes(dir.path(), {0, 1});
  const std::string second = (dir.path() / frame_name(1, "depth.png")).string();
  write_png_u16(second, Image<uint16_t>(kW, kH + 2));
  auto ds = open_dataset(dir.str());
  EXPECT_TRUE(fails_naming([&] { ds->frame(1); }, {second, "32x26", "32x24"}));
}

}  // namespace
}  // namespace hf::io::test
