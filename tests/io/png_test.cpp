// PNG reader and writer: exact round trips, and every kind of bad file gives an InputError naming it.
#include "io/png.hpp"

#include <png.h>

#include "io/io_test_util.hpp"
#include "io/png_probe.hpp"

namespace hf::io::test {
namespace {

TEST(Png, U16RoundTripIsIdentical) {
  TempDir dir("png");
  Image<uint16_t> img = random_depth(37, 23, 1, 0, 65535);
  img(0, 0) = 0;
  img(1, 0) = 65535;
  img(2, 0) = 256;
  img(3, 0) = 1;
  write_png_u16(dir.str("a.png"), img);
  const Image<uint16_t> back = read_png_u16(dir.str("a.png"));
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.data, img.data);
}

TEST(Png, Rgb8IsWrittenAsRgb) {
  TempDir dir("png");
  Image<Rgb8> img(5, 3);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) img(x, y) = {static_cast<uint8_t>(x * 50), static_cast<uint8_t>(y * 100), 7};
  }
  const std::string path = dir.str("c.png");
  write_png_rgb8(path, img);

  png_image decoded{};
  decoded.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&decoded, path.c_str()));
  EXPECT_EQ(decoded.width, 5u);
  EXPECT_EQ(decoded.height, 3u);
  EXPECT_EQ(decoded.format & PNG_FORMAT_FLAG_COLOR, static_cast<png_uint_32>(PNG_FORMAT_FLAG_COLOR));
  decoded.format = PNG_FORMAT_RGB;
  std::vector<uint8_t> px(PNG_IMAGE_SIZE(decoded));
  ASSERT_TRUE(png_image_finish_read(&decoded, nullptr, px.data(), 0, nullptr));
  EXPECT_EQ(px[3 * (2 * 5 + 4) + 0], 200);  // pixel (4, 2)
  EXPECT_EQ(px[3 * (2 * 5 + 4) + 1], 200);
  EXPECT_EQ(px[3 * (2 * 5 + 4) + 2], 7);

  // And it is refused as depth, by name.
  EXPECT_TRUE(fails_naming([&] { read_png_u16(path); }, {path, "8-bit RGB", "16-bit grayscale"}));
}

TEST(Png, EightBitGrayIsRefusedAsDepth) {
  TempDir dir("png");
  const std::string path = dir.str("gray8.png");
  std::vector<uint8_t> px(8 * 4, 100);
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  img.width = 8;
  img.height = 4;
  img.format = PNG_FORMAT_GRAY;
  ASSERT_TRUE(png_image_write_to_file(&img, path.c_str(), 0, px.data(), 0, nullptr));
  EXPECT_TRUE(
      fails_naming([&] { read_png_u16(path); }, {path, "is 8-bit grayscale", "depth must be 16-bit grayscale"}));
}

TEST(Png, MissingFileIsNamed) {
  TempDir dir("png");
  const std::string path = dir.str("nothere.png");
  EXPECT_TRUE(fails_naming([&] { read_png_u16(path); }, {path, "cannot open"}));
}

TEST(Png, EmptyFileIsNamed) {
  TempDir dir("png");
  write_bytes(dir.path() / "empty.png", {});
  EXPECT_TRUE(fails_naming([&] { read_png_u16(dir.str("empty.png")); }, {dir.str("empty.png"), "empty"}));
}

TEST(Png, RandomBytesAreRefused) {
  TempDir dir("png");
  std::mt19937 rng(7);
  std::vector<unsigned char> junk(1000);
  for (auto& b : junk) b = static_cast<unsigned char>(rng());
  write_bytes(dir.path() / "junk.png", junk);
  EXPECT_TRUE(fails_naming([&] { read_png_u16(dir.str("junk.png")); }, {dir.str("junk.png"), "not a PNG"}));

  // A valid signature followed by junk reaches libpng, which must fail cleanly.
  const unsigned char sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  std::copy(sig, sig + 8, junk.begin());
  write_bytes(dir.path() / "junk2.png", junk);
  EXPECT_TRUE(fails_naming([&] { read_png_u16(dir.str("junk2.png")); }, {dir.str("junk2.png"), "corrupt PNG"}));
}

TEST(Png, TruncatedFileIsRefused) {
  TempDir dir("png");
  write_png_u16(dir.str("full.png"), random_depth(64, 48, 3));
  const std::vector<unsigned char> full = read_bytes(dir.path() / "full.png");
  ASSERT_GT(full.size(), 100u);
  const std::vector<unsigned char> half(full.begin(), full.begin() + full.size() / 2);
  write_bytes(dir.path() / "half.png", half);
  EXPECT_TRUE(fails_naming([&] { read_png_u16(dir.str("half.png")); }, {dir.str("half.png"), "corrupt PNG"}));

  // Every cut, from inside the header to just before IEND's CRC, fails the same way.
  for (size_t n = 9; n < full.size(); n += std::max<size_t>(1, full.size() / 40)) {
    write_bytes(dir.path() / "cut.png", std::vector<unsigned char>(full.begin(), full.begin() + n));
    EXPECT_TRUE(fails_naming([&] { read_png_u16(dir.str("cut.png")); }, {dir.str("cut.png")})) << "cut at " << n;
  }
}

TEST(Png, FlippedBytesNeverCrash) {
  TempDir dir("png");
  write_png_u16(dir.str("full.png"), random_depth(32, 16, 4));
  const std::vector<unsigned char> full = read_bytes(dir.path() / "full.png");
  std::mt19937 rng(11);
  int refused = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<unsigned char> bad = full;
    bad[8 + rng() % (bad.size() - 8)] ^= static_cast<unsigned char>(1 + rng() % 255);
    write_bytes(dir.path() / "bad.png", bad);
    try {
      const Image<uint16_t> img = read_png_u16(dir.str("bad.png"));
      EXPECT_EQ(img.size(), static_cast<size_t>(img.width) * img.height);  // a flip in an ignored byte
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(dir.str("bad.png")), std::string::npos) << e.what();
      ++refused;
    }
  }
  EXPECT_GT(refused, 40);  // CRCs catch nearly every flip
}

TEST(Png, ProbeReadsTheHeaderOnly) {
  TempDir dir("png");
  write_png_u16(dir.str("d.png"), Image<uint16_t>(12, 7));
  const auto p = probe_png(dir.str("d.png"));
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->width, 12);
  EXPECT_EQ(p->height, 7);
  EXPECT_EQ(p->bit_depth, 16);
  EXPECT_EQ(p->color_type, 0);
  EXPECT_FALSE(probe_png(dir.str("none.png")).has_value());
}

TEST(Png, WriteErrorsNameTheFile) {
  TempDir dir("png");
  const std::string path = dir.str("no/such/dir/x.png");
  EXPECT_TRUE(fails_naming([&] { write_png_u16(path, Image<uint16_t>(4, 4)); }, {path, "cannot open for writing"}));
  Image<uint16_t> bad(4, 4);
  bad.data.pop_back();
  EXPECT_TRUE(fails_naming([&] { write_png_u16(dir.str("b.png"), bad); }, {dir.str("b.png")}));
  EXPECT_TRUE(fails_naming([&] { write_png_u16(dir.str("e.png"), Image<uint16_t>()); }, {dir.str("e.png")}));
}

}  // namespace
}  // namespace hf::io::test
