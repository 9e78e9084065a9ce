// tests/support/compare.hpp: the helper every schedule comparison relies on must itself fail.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "support/compare.hpp"

namespace hf::test {
namespace {

bool contains(const ::testing::AssertionResult& r, const std::string& s) {
  return std::string(r.message()).find(s) != std::string::npos;
}

TEST(Compare, IdenticalImagesPass) {
  const Image<float> a(5, 4, 1.25f);
  EXPECT_TRUE(images_near(a, a, 0.0));
}

TEST(Compare, ReportsMaxMeanAndFirstBadPixel) {
  Image<float> a(6, 5, 1.0f), b(6, 5, 1.0f);
  a(2, 1) = 1.5f;
  a(4, 3) = 1.2f;
  const auto r = images_near(a, b, 0.1);
  EXPECT_FALSE(r);
  EXPECT_TRUE(contains(r, "max abs error 0.5 at (2, 1)")) << r.message();
  EXPECT_TRUE(contains(r, "first bad pixel (2, 1): actual 1.5, expected 1")) << r.message();
  EXPECT_TRUE(contains(r, "2 over tolerance")) << r.message();
  const ImageDiff d = diff_images(a, b, 0.1);
  EXPECT_EQ(d.compared, 30u);
  EXPECT_EQ(d.over, 2u);
  EXPECT_NEAR(d.max_abs, 0.5, 1e-6);
  EXPECT_NEAR(d.mean_abs, 0.7 / 30, 1e-6);
  EXPECT_EQ(d.bad_x, 2);
  EXPECT_EQ(d.bad_y, 1);
  // Within tolerance, or within an allowed outlier fraction, it passes.
  EXPECT_TRUE(images_near(a, b, 0.6));
  EXPECT_TRUE(images_near(a, b, 0.1, NearOptions{0.07, 0.0}));
  EXPECT_FALSE(images_near(a, b, 0.1, NearOptions{0.06, 0.0}));
}

TEST(Compare, ValidityMismatchFails) {
  Image<float> a(4, 4, 2.0f), b(4, 4, 2.0f);
  b(3, 2) = 0.0f;  // no data in expected only
  const auto r = images_near(a, b, 1.0);
  EXPECT_FALSE(r);
  EXPECT_TRUE(contains(r, "1 validity mismatches")) << r.message();
  EXPECT_TRUE(contains(r, "(3, 2): actual 2, expected 0 [invalid]")) << r.message();
  EXPECT_TRUE(images_near(a, b, 1.0, NearOptions{0.0, 1.0 / 16}));
  // Invalid in both is a match.
  a(3, 2) = 0.0f;
  EXPECT_TRUE(images_near(a, b, 0.0));
}

TEST(Compare, NaNIsNeverNear) {
  Image<float> a(3, 3, 1.0f), b(3, 3, 1.0f);
  a(1, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(images_near(a, b, 1e9));
}

TEST(Compare, SizeMismatchFails) {
  const auto r = images_near(Image<float>(4, 3), Image<float>(3, 4), 1.0);
  EXPECT_FALSE(r);
  EXPECT_TRUE(contains(r, "size differs")) << r.message();
}

TEST(Compare, Vec3UsesEuclideanDistanceAndInvalidNormals) {
  Image<Vec3f> a(3, 2, Vec3f{0, 0, -1}), b(3, 2, Vec3f{0, 0, -1});
  a(1, 0) = {0.03f, 0.04f, -1.0f};  // distance 0.05
  EXPECT_TRUE(images_near(a, b, 0.051));
  EXPECT_FALSE(images_near(a, b, 0.049));
  b(2, 1) = {kInvalidNormal, 0, 0};
  const auto r = images_near(a, b, 0.1);
  EXPECT_FALSE(r);
  EXPECT_TRUE(contains(r, "(2, 1)")) << r.message();
  a(2, 1) = {0, 0, 0};  // a zero vertex is invalid too: both invalid now
  EXPECT_TRUE(images_near(a, b, 0.1));
}

}  // namespace
}  // namespace hf::test
