// SLAMBench1 .raw files written by the test, read back; truncated and corrupt files are named with
// the frame and byte offset.
#include "io/io_test_util.hpp"
#include "io/tum_writer.hpp"

namespace hf::io::test {
namespace {

constexpr int kRawW = 16, kRawH = 12;

void put32(std::vector<unsigned char>& b, uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<unsigned char>(v >> (8 * i)));
}

/// One frame: header, depth (little-endian), header, rgb.
void put_frame(std::vector<unsigned char>& b, const Image<uint16_t>& d, uint32_t w_rgb, uint32_t h_rgb) {
  put32(b, static_cast<uint32_t>(d.width));
  put32(b, static_cast<uint32_t>(d.height));
  for (uint16_t v : d.data) {
    b.push_back(static_cast<unsigned char>(v & 0xff));
    b.push_back(static_cast<unsigned char>(v >> 8));
  }
  put32(b, w_rgb);
  put32(b, h_rgb);
  b.insert(b.end(), 3ull * w_rgb * h_rgb, 0x5a);
}

std::vector<unsigned char> make_raw(int n) {
  std::vector<unsigned char> b;
  for (int i = 0; i < n; ++i) put_frame(b, random_depth(kRawW, kRawH, static_cast<uint32_t>(i), 1, 20000), kRawW, kRawH);
  return b;
}

const size_t kFrameBytes = 8 + 2 * kRawW * kRawH + 8 + 3 * kRawW * kRawH;

TEST(SlambenchRaw, ReadsEveryFrame) {
  TempDir dir("raw");
  const fs::path file = dir.path() / "seq.raw";
  write_bytes(file, make_raw(3));
  auto ds = open_dataset(file.string());
  const DatasetInfo& info = ds->info();
  EXPECT_EQ(info.kind, "slambench-raw");
  EXPECT_EQ(info.width, kRawW);
  EXPECT_EQ(info.height, kRawH);
  EXPECT_EQ(info.units_per_metre, 1000.0f);
  EXPECT_EQ(info.camera.fx, 531.15f);
  EXPECT_EQ(info.camera.fy, 531.15f);
  EXPECT_EQ(info.camera.cx, 320.0f);
  EXPECT_EQ(info.camera.cy, 240.0f);
  EXPECT_TRUE(info.ground_truth.empty());
  ASSERT_EQ(ds->size(), 3u);
  for (size_t i : {2, 0, 1}) {  // any order
    const DepthFrame f = ds->frame(i);
    EXPECT_EQ(f.depth.width, kRawW);
    EXPECT_EQ(f.depth.data, random_depth(kRawW, kRawH, static_cast<uint32_t>(i), 1, 20000).data) << i;
    EXPECT_DOUBLE_EQ(f.timestamp_s, i / 30.0);
    EXPECT_EQ(f.units_per_metre, 1000.0f);
  }
  EXPECT_TRUE(fails_naming([&] { ds->frame(3); }, {file.string(), "out of range"}));
}

TEST(SlambenchRaw, OverridesReplaceCameraAndUnits) {
  TempDir dir("raw");
  const fs::path file = dir.path() / "seq.RAW";
  write_bytes(file, make_raw(1));
  DatasetOverrides o;
  o.camera = Intrinsics{481.2f, 480.0f, 319.5f, 239.5f};
  o.units_per_metre = 5000.0f;
  auto ds = open_dataset(file.string(), o);
  EXPECT_EQ(ds->info().camera.fx, 481.2f);
  EXPECT_EQ(ds->info().units_per_metre, 5000.0f);
  EXPECT_EQ(ds->frame(0).units_per_metre, 5000.0f);

  o.units_per_metre = 0.0f;
  EXPECT_TRUE(fails_naming([&] { open_dataset(file.string(), o); }, {file.string(), "units_per_metre"}));
  o.units_per_metre.reset();
  o.camera = Intrinsics{-1.0f, 480.0f, 319.5f, 239.5f};
  EXPECT_TRUE(fails_naming([&] { open_dataset(file.string(), o); }, {file.string(), "camera override"}));
}

TEST(SlambenchRaw, TruncatedLastFrameNamesFrameAndOffset) {
  TempDir dir("raw");
  const fs::path file = dir.path() / "cut.raw";
  std::vector<unsigned char> b = make_raw(3);
  b.resize(b.size() - 10);
  write_bytes(file, b);
  EXPECT_TRUE(fails_naming(
      [&] { open_dataset(file.string()); },
      {file.string(), "frame 2", "byte offset " + std::to_string(2 * kFrameBytes), "truncated", "rgb image"}));
  b.resize(2 * kFrameBytes + 8 + 100);  // inside frame 2's depth
  write_bytes(file, b);
  EXPECT_TRUE(
      fails_naming([&] { open_dataset(file.string()); }, {file.string(), "frame 2", "depth image", "truncated"}));
  b.resize(kFrameBytes + 5);  // inside frame 1's header
  write_bytes(file, b);
  EXPECT_TRUE(fails_naming([&] { open_dataset(file.string()); },
                           {file.string(), "frame 1", "byte offset " + std::to_string(kFrameBytes), "depth header"}));
}

TEST(SlambenchRaw, AbsurdHeadersAreRefused) {
  TempDir dir("raw");
  const fs::path file = dir.path() / "bad.raw";
  std::vector<unsigned char> b;
  put32(b, 100000);
  put32(b, 12);
  b.resize(4096, 0);
  write_bytes(file, b);
  EXPECT_TRUE(fails_naming([&] { open_dataset(file.string()); }, {file.string(), "frame 0", "100000x12"}));

  b = make_raw(1);
  b[2 * kRawW * kRawH + 8] = 0;  // rgb width 0
  write_bytes(file, b);
  EXPECT_TRUE(fails_naming([&] { open_dataset(file.string()); }, {file.string(), "frame 0", "rgb header says 0x12"}));

  b = make_raw(1);
  put_frame(b, random_depth(kRawW + 1, kRawH, 1), kRawW + 1, kRawH);
  write_bytes(file, b);
  EXPECT_TRUE(fails_naming([&] { open_dataset(file.string()); }, {file.string(), "frame 1", "17x12", "16x12"}));

  write_bytes(file, {});
  EXPECT_TRUE(fails_naming([&] { open_dataset(file.string()); }, {file.string(), "empty"}));
}

TEST(SlambenchRaw, WritesAsTumFolderInFiveThousandUnits) {
  TempDir dir("raw");
  const fs::path file = dir.path() / "seq.raw";
  write_bytes(file, make_raw(2));
  auto raw = open_dataset(file.string());
  write_tum_folder(dir.str("tum"), *raw);
  auto tum = open_dataset(dir.str("tum"));
  ASSERT_EQ(tum->size(), 2u);
  EXPECT_EQ(tum->info().camera.fx, 531.15f);
  for (size_t i = 0; i < 2; ++i) {
    const DepthFrame a = raw->frame(i), b = tum->frame(i);
    EXPECT_NEAR(b.timestamp_s, a.timestamp_s, 5e-7);
    for (size_t p = 0; p < a.depth.size(); ++p) ASSERT_EQ(b.depth.data[p], std::min(65535, 5 * a.depth.data[p]));
  }
}

}  // namespace
}  // namespace hf::io::test
