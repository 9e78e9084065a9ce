// hw vertex2normal (src/kernels/vertex2normal/vertex2normal_hw.hpp) against ref on the
// lr2-trajectory frames at all three pyramid levels. The design stays in float and clamps the
// border as ref does, so it must match ref bit for bit (well inside the thesis's 0.02 %); plus a
// plane's normals and the invalid rules.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "eval/kernel_error.hpp"
#include "hw/image_frames.hpp"
#include "kernels/hw.hpp"
#include "kernels/ref.hpp"

namespace hf::test {
namespace {

bool bitwise_equal(const Image<Vec3f>& a, const Image<Vec3f>& b) {
  return a.width == b.width && a.height == b.height &&
         std::memcmp(a.data.data(), b.data.data(), a.data.size() * sizeof(Vec3f)) == 0;
}

TEST(Vertex2NormalHw, EqualsRefOnLr2Frames) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  for (bool noisy : {false, true}) {
    eval::KernelError total;
    for (const ImageFrame& f : image_frames()) {
      if (f.noisy != noisy) continue;
      for (int l = 0; l < kImageLevels; ++l) {
        Image<Vec3f> out;
        ASSERT_NO_THROW(hw::vertex2normal(ctx, out, f.vertex[l]));  // streams drained
        eval::merge(total, eval::compare_normal(f.normal[l], out));
        EXPECT_TRUE(bitwise_equal(out, f.normal[l])) << f.name() << ", level " << l;
      }
    }
    std::printf("vertex2normal, %s: %s\n", noisy ? "noisy" : "noise-free", describe(total).c_str());
    RecordProperty(noisy ? "noisy" : "noise_free", describe(total));
    SCOPED_TRACE(describe(total));
    EXPECT_GT(total.elements, 100000u);
    EXPECT_EQ(total.mean_rel_error_pct, 0.0);  // thesis target 0.02 %; float throughout: exact
    EXPECT_EQ(total.max_abs_error, 0.0);
    EXPECT_EQ(total.validity_mismatches, 0u);
  }
}

TEST(Vertex2NormalHw, TiltedPlaneHasOneNormalEverywhere) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  // z = 2 + 0.5 x_m: every pixel's normal is normalize(-0.5, 0, 1) up to sign convention,
  // including the clamped border (one-sided differences on a plane are still in the plane).
  const int w = 40, h = 30;
  Image<Vec3f> v(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float xm = 0.01f * (x - 20), ym = 0.01f * (y - 15);
      v(x, y) = Vec3f{xm, ym, 2.0f + 0.5f * xm};
    }
  Image<Vec3f> ref, out;
  ref::vertex2normal(ref, v);
  hw::vertex2normal(ctx, out, v);
  EXPECT_TRUE(bitwise_equal(ref, out));
  const double n = std::sqrt(1.25);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      ASSERT_TRUE(valid_normal(out(x, y))) << x << ", " << y;
      EXPECT_NEAR(std::fabs(out(x, y).x), 0.5 / n, 1e-4);
      EXPECT_NEAR(out(x, y).y, 0.0, 1e-4);
      EXPECT_NEAR(std::fabs(out(x, y).z), 1.0 / n, 1e-4);
    }
}

TEST(Vertex2NormalHw, AHoleInvalidatesItselfAndItsFourNeighbours) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  Image<Vec3f> v(9, 9);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 9; ++x) v(x, y) = Vec3f{0.01f * x, 0.01f * y, 1.0f};
  v(4, 4) = Vec3f{0, 0, 0};
  Image<Vec3f> ref, out;
  ref::vertex2normal(ref, v);
  hw::vertex2normal(ctx, out, v);
  EXPECT_TRUE(bitwise_equal(ref, out));
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 9; ++x) {
      const bool hit = (x == 4 && std::abs(y - 4) <= 1) || (y == 4 && std::abs(x - 4) <= 1);
      EXPECT_EQ(valid_normal(out(x, y)), !hit) << x << ", " << y;
    }
}

TEST(Vertex2NormalHw, RejectsImagesBeyondTheDesign) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  Image<Vec3f> out;
  EXPECT_THROW(hw::vertex2normal(ctx, out, Image<Vec3f>(641, 2)), InputError);
}

}  // namespace
}  // namespace hf::test
