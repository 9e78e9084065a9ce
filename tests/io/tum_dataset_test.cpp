// TUM RGB-D / ICL-NUIM folders: write_tum_folder -> open_dataset round trips, hand-made folders
// in both association orders, and every malformed input named by file (and line).
#include "io/io_test_util.hpp"
#include "io/png.hpp"
#include "io/trajectory_io.hpp"
#include "io/tum_writer.hpp"

namespace hf::io::test {
namespace {

constexpr int kTumW = 40, kTumH = 30;

MemoryDataset make_memory_dataset(size_t n, float units_per_metre, uint16_t max_raw, bool with_gt) {
  MemoryDataset d;
  d.info_.kind = "synthetic";
  d.info_.path = "memory";
  d.info_.width = kTumW;
  d.info_.height = kTumH;
  d.info_.camera = {500.5f, 501.25f, 20.1f, 14.9f};
  d.info_.units_per_metre = units_per_metre;
  for (size_t i = 0; i < n; ++i) {
    DepthFrame f;
    f.timestamp_s = 1341846313.553992 + i * 0.033333;
    f.depth = random_depth(kTumW, kTumH, static_cast<uint32_t>(100 + i), 1, max_raw);
    f.units_per_metre = units_per_metre;
    d.frames_.push_back(f);
    if (with_gt) {
      TimedPose p;
      p.timestamp_s = f.timestamp_s;
      p.pose.topLeftCorner<3, 3>() =
          Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
      p.pose.topRightCorner<3, 1>() = Eigen::Vector3d(0.01 * i, -0.5, 1.25 + i);
      d.info_.ground_truth.push_back(p);
    }
  }
  return d;
}

TEST(TumDataset, WriteThenOpenGivesIdenticalFrames) {
  TempDir dir("tumw");
  MemoryDataset src = make_memory_dataset(4, 5000.0f, 65535, true);
  std::vector<std::pair<size_t, size_t>> calls;
  write_tum_folder(dir.str("seq"), src, 0, [&](size_t i, size_t n) { calls.emplace_back(i, n); });
  ASSERT_EQ(calls.size(), 4u);
  EXPECT_EQ(calls.back(), std::make_pair(size_t{4}, size_t{4}));

  auto ds = open_dataset(dir.str("seq"));
  const DatasetInfo& info = ds->info();
  EXPECT_EQ(info.kind, "tum");
  EXPECT_EQ(info.path, dir.str("seq"));
  EXPECT_EQ(info.width, kTumW);
  EXPECT_EQ(info.height, kTumH);
  EXPECT_EQ(info.units_per_metre, 5000.0f);
  EXPECT_EQ(info.camera.fx, 500.5f);
  EXPECT_EQ(info.camera.fy, 501.25f);
  EXPECT_EQ(info.camera.cx, 20.1f);
  EXPECT_EQ(info.camera.cy, 14.9f);
  ASSERT_EQ(ds->size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    const DepthFrame f = ds->frame(i);
    EXPECT_EQ(f.depth.data, src.frames_[i].depth.data) << i;
    EXPECT_NEAR(f.timestamp_s, src.frames_[i].timestamp_s, 5e-7) << i;
    EXPECT_EQ(f.units_per_metre, 5000.0f);
  }
  ASSERT_EQ(info.ground_truth.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(info.ground_truth[i].timestamp_s, src.info_.ground_truth[i].timestamp_s, 5e-7);
    EXPECT_TRUE(info.ground_truth[i].pose.isApprox(src.info_.ground_truth[i].pose, 1e-9)) << i;
  }
}

TEST(TumDataset, MillimetreFramesAreConvertedTo5000UnitsPerMetre) {
  TempDir dir("tumw");
  MemoryDataset src = make_memory_dataset(2, 1000.0f, 20000, false);
  src.frames_[0].depth(0, 0) = 0;
  src.frames_[0].depth(1, 0) = 13107;  // 65535 in 5000 units
  src.frames_[0].depth(2, 0) = 13108;  // saturates
  write_tum_folder(dir.str("seq"), src);
  auto ds = open_dataset(dir.str("seq"));
  EXPECT_TRUE(ds->info().ground_truth.empty());
  EXPECT_FALSE(fs::exists(dir.path() / "seq" / "groundtruth.txt"));
  for (size_t i = 0; i < 2; ++i) {
    const DepthFrame f = ds->frame(i);
    EXPECT_EQ(f.units_per_metre, 5000.0f);
    for (size_t p = 0; p < f.depth.size(); ++p) {
      const int want = std::min(65535, 5 * src.frames_[i].depth.data[p]);
      ASSERT_EQ(f.depth.data[p], want) << "frame " << i << " pixel " << p;
    }
  }
  const DepthFrame f0 = ds->frame(0);
  EXPECT_EQ(f0.depth(0, 0), 0);
  EXPECT_EQ(f0.depth(1, 0), 65535);
  EXPECT_EQ(f0.depth(2, 0), 65535);
}

TEST(TumDataset, NonIntegerUnitRatioRoundsToNearest) {
  TempDir dir("tumw");
  MemoryDataset src = make_memory_dataset(1, 3000.0f, 30000, false);
  write_tum_folder(dir.str("seq"), src);
  const DepthFrame f = open_dataset(dir.str("seq"))->frame(0);
  for (size_t p = 0; p < f.depth.size(); ++p) {
    const double want = std::min(65535.0, std::round(src.frames_[0].depth.data[p] * 5000.0 / 3000.0));
    ASSERT_EQ(f.depth.data[p], want) << p;
  }
}

TEST(TumDataset, WritesOnlyTheFirstNFramesAndKeepsEqualTimestampsApart) {
  TempDir dir("tumw");
  MemoryDataset src = make_memory_dataset(5, 5000.0f, 65535, false);
  src.frames_[1].timestamp_s = src.frames_[0].timestamp_s;
  write_tum_folder(dir.str("seq"), src, 3);
  auto ds = open_dataset(dir.str("seq"));
  ASSERT_EQ(ds->size(), 3u);
  EXPECT_EQ(ds->frame(0).depth.data, src.frames_[0].depth.data);
  EXPECT_EQ(ds->frame(1).depth.data, src.frames_[1].depth.data);
  EXPECT_EQ(ds->frame(2).depth.data, src.frames_[2].depth.data);
  write_tum_folder(dir.str("all"), src, 99);
  EXPECT_EQ(open_dataset(dir.str("all"))->size(), 5u);
}

/// A TUM folder made by hand: depth/<i>.png, rgb/<i>.png (8-bit), and the given list files.
void make_tum_folder(const fs::path& dir, int n, int w = kTumW, int h = kTumH) {
  fs::create_directories(dir / "depth");
  fs::create_directories(dir / "rgb");
  for (int i = 0; i < n; ++i) {
    write_png_u16((dir / "depth" / (std::to_string(i) + ".png")).string(),
                  random_depth(w, h, static_cast<uint32_t>(i)));
    write_png_rgb8((dir / "rgb" / (std::to_string(i) + ".png")).string(), Image<Rgb8>(w, h));
  }
  fs::create_directories(dir / "depth");
}

TEST(TumDataset, HandMadeFolderUsesTumDefaults) {
  TempDir dir("tumh");
  const fs::path seq = dir.path() / "rgbd_dataset_freiburg3_long_office_household";
  make_tum_folder(seq, 3);
  write_text(seq / "depth.txt",
             "# depth maps\n# timestamp filename\n10.5 depth/0.png\n\n11.0\tdepth/1.png\n11.5 depth/2.png\n");
  write_text(seq / "groundtruth.txt", "# gt\n10.4 1 2 3 0 0 0 1\n10.6 1 2 3 0 0 0 1\n");
  auto ds = open_dataset(seq.string());
  EXPECT_EQ(ds->info().kind, "tum");  // "office" in a freiburg name is still TUM
  EXPECT_EQ(ds->info().camera.fx, tum_default_intrinsics().fx);
  EXPECT_EQ(ds->info().camera.cy, 239.5f);
  EXPECT_EQ(ds->info().ground_truth.size(), 2u);
  ASSERT_EQ(ds->size(), 3u);
  EXPECT_DOUBLE_EQ(ds->frame(1).timestamp_s, 11.0);
  EXPECT_EQ(ds->frame(2).depth.data, random_depth(kTumW, kTumH, 2).data);
  EXPECT_TRUE(fails_naming([&] { ds->frame(3); }, {seq.string(), "frame 3 out of range"}));
}

TEST(TumDataset, IclNuimFolderGetsIclIntrinsicsUnlessCameraTxt) {
  TempDir dir("tumh");
  for (const char* name : {"living_room_traj2_frei_png", "LR_KT2", "office_room_traj0", "ICL_whatever"}) {
    const fs::path seq = dir.path() / name;
    make_tum_folder(seq, 1);
    write_text(seq / "associations.txt", "0 depth/0.png 0 rgb/0.png\n");
    auto ds = open_dataset(seq.string() + "/");  // a trailing slash must not hide the name
    EXPECT_EQ(ds->info().kind, "icl-nuim") << name;
    EXPECT_EQ(ds->info().camera.fx, 481.2f) << name;
    EXPECT_EQ(ds->info().camera.fy, 480.0f) << name;
    EXPECT_EQ(ds->info().units_per_metre, 5000.0f);
  }
  const fs::path seq = dir.path() / "lr_kt0";
  make_tum_folder(seq, 1);
  write_text(seq / "associations.txt", "0 depth/0.png 0 rgb/0.png\n");
  write_text(seq / "camera.txt", "# fx fy cx cy\n400 401 300.5 200.25\n");
  auto ds = open_dataset(seq.string());
  EXPECT_EQ(ds->info().kind, "icl-nuim");
  EXPECT_EQ(ds->info().camera.fx, 400.0f);
  EXPECT_EQ(ds->info().camera.cy, 200.25f);
}

TEST(TumDataset, AssociationsInEitherColumnOrder) {
  TempDir dir("tuma");
  const fs::path seq = dir.path() / "seq";
  make_tum_folder(seq, 2);
  write_text(seq / "associations.txt", "1.0 rgb/0.png 1.01 depth/0.png\n2.0 rgb/1.png 2.01 depth/1.png\n");
  auto a = open_dataset(seq.string());
  ASSERT_EQ(a->size(), 2u);
  EXPECT_DOUBLE_EQ(a->frame(1).timestamp_s, 2.01);
  EXPECT_EQ(a->frame(1).depth.data, random_depth(kTumW, kTumH, 1).data);

  write_text(seq / "associations.txt", "1.01 depth/0.png 1.0 rgb/0.png\n2.01 depth/1.png 2.0 rgb/1.png\n");
  auto b = open_dataset(seq.string());
  EXPECT_DOUBLE_EQ(b->frame(0).timestamp_s, 1.01);
  EXPECT_EQ(b->frame(0).depth.data, random_depth(kTumW, kTumH, 0).data);
}

TEST(TumDataset, AssociationsWithUninformativeNamesUseTheSixteenBitFile) {
  TempDir dir("tuma");
  const fs::path seq = dir.path() / "seq";
  fs::create_directories(seq / "a");
  fs::create_directories(seq / "b");
  write_png_rgb8((seq / "a" / "0.png").string(), Image<Rgb8>(kTumW, kTumH));
  write_png_u16((seq / "b" / "0.png").string(), random_depth(kTumW, kTumH, 9));
  write_text(seq / "associations.txt", "5 a/0.png 6 b/0.png\n");
  auto ds = open_dataset(seq.string());
  EXPECT_DOUBLE_EQ(ds->frame(0).timestamp_s, 6.0);
  EXPECT_EQ(ds->frame(0).depth.data, random_depth(kTumW, kTumH, 9).data);

  write_png_rgb8((seq / "b" / "0.png").string(), Image<Rgb8>(kTumW, kTumH));
  EXPECT_TRUE(fails_naming([&] { open_dataset(seq.string()); },
                           {(seq / "associations.txt").string() + ":1:", "cannot tell", "neither"}));
}

TEST(TumDataset, MalformedListLinesNameFileAndLine) {
  TempDir dir("tumm");
  const fs::path seq = dir.path() / "seq";
  make_tum_folder(seq, 2);
  const std::string assoc = (seq / "associations.txt").string();
  write_text(assoc, "1 rgb/0.png 1 depth/0.png\n# ok\n2 rgb/1.png depth/1.png\n");
  EXPECT_TRUE(fails_naming([&] { open_dataset(seq.string()); }, {assoc + ":3:", "4 fields", "got 3"}));
  write_text(assoc, "1 rgb/0.png one depth/0.png\n");
  EXPECT_TRUE(fails_naming([&] { open_dataset(seq.string()); }, {assoc + ":1:", "'one' is not a number"}));

  const std::string list = (seq / "depth.txt").string();
  write_text(list, "1 depth/0.png\n2 depth/1.png extra\n");
  EXPECT_TRUE(fails_naming([&] { open_dataset(seq.string()); }, {list + ":2:", "2 fields"}));
  write_text(list, "x1 depth/0.png\n");
  EXPECT_TRUE(fails_naming([&] { open_dataset(seq.string()); }, {list + ":1:", "not a number"}));
  write_text(list, "# nothing\n");
  EXPECT_TRUE(fails_naming([&] { open_dataset(seq.string()); }, {list, "no frames"}));

  write_text(list, "1 depth/0.png\n");
  const std::string gt = (seq / "groundtruth.txt").string();
  write_text(gt, "1 0 0 0 0 0 0 1\n2 0 0 0 0 0 1\n");
  EXPECT_TRUE(fails_naming([&] { open_dataset(seq.string()); }, {gt + ":2:", "8 fields"}));
  fs::remove(gt);
  write_text(seq / "camera.txt", "525 525 319.5\n");
  EXPECT_TRUE(
      fails_naming([&] { open_dataset(seq.string()); }, {(seq / "camera.txt").string() + ":1:", "fx fy cx cy"}));
}

TEST(TumDataset, MissingPngIsNamedAtOpen) {
  TempDir dir("tumm");
  const fs::path seq = dir.path() / "seq";
  make_tum_folder(seq, 2);
  write_text(seq / "depth.txt", "1 depth/0.png\n2 depth/7.png\n");
  EXPECT_TRUE(fails_naming([&] { open_dataset(seq.string()); },
                           {(seq / "depth.txt").string() + ":2:", (seq / "depth" / "7.png").string(), "no such file"}));
}

TEST(TumDataset, FrameOfAnotherSizeIsNamedWithBothSizes) {
  TempDir dir("tumm");
  const fs::path seq = dir.path() / "seq";
  make_tum_folder(seq, 2);
  write_png_u16((seq / "depth" / "1.png").string(), random_depth(kTumW + 1, kTumH, 1));
  write_text(seq / "depth.txt", "1 depth/0.png\n2 depth/1.png\n");
  auto ds = open_dataset(seq.string());
  EXPECT_NO_THROW(ds->frame(0));
  EXPECT_TRUE(fails_naming([&] { ds->frame(1); },
                           {(seq / "depth" / "1.png").string(), "41x30", "40x30", (seq / "depth" / "0.png").string()}));
}

TEST(TumDataset, BadPngsAreNamed) {
  TempDir dir("tumm");
  const fs::path seq = dir.path() / "seq";
  make_tum_folder(seq, 3);
  write_text(seq / "depth.txt", "1 depth/0.png\n2 depth/1.png\n3 rgb/2.png\n");
  const std::vector<unsigned char> full = read_bytes(seq / "depth" / "0.png");
  write_bytes(seq / "depth" / "1.png", std::vector<unsigned char>(full.begin(), full.begin() + full.size() / 2));
  auto ds = open_dataset(seq.string());
  EXPECT_TRUE(fails_naming([&] { ds->frame(1); }, {(seq / "depth" / "1.png").string(), "corrupt"}));
  EXPECT_TRUE(fails_naming([&] { ds->frame(2); }, {(seq / "rgb" / "2.png").string(), "8-bit RGB", "16-bit grayscale"}));
  // The first frame is read at open, so an 8-bit first frame fails there.
  write_text(seq / "depth.txt", "3 rgb/2.png\n");
  EXPECT_TRUE(fails_naming([&] { open_dataset(seq.string()); }, {(seq / "rgb" / "2.png").string(), "8-bit RGB"}));
}

TEST(TumDataset, WriterErrorsNameTheFolder) {
  TempDir dir("tumw");
  write_text(dir.path() / "file", "x");
  MemoryDataset src = make_memory_dataset(1, 5000.0f, 100, false);
  const std::string bad = dir.str("file/seq");
  EXPECT_TRUE(fails_naming([&] { write_tum_folder(bad, src); }, {bad, "cannot create directory"}));
}

}  // namespace
}  // namespace hf::io::test
