// hw depth2vertex (src/kernels/depth2vertex/depth2vertex_hw.hpp) against ref on the
// lr2-trajectory frames at all three pyramid levels: the thesis's 0.09 % mean relative error;
// d = 0 gives (0, 0, 0) exactly; an analytic plane.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "eval/kernel_error.hpp"
#include "hw/image_frames.hpp"
#include "kernels/hw.hpp"
#include "kernels/ref.hpp"

namespace hf::test {
namespace {

TEST(Depth2VertexHw, MeetsTheThesisTargetOnLr2Frames) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  for (bool noisy : {false, true}) {
    eval::KernelError total;
    for (const ImageFrame& f : image_frames()) {
      if (f.noisy != noisy) continue;
      for (int l = 0; l < kImageLevels; ++l) {
        Image<Vec3f> out;
        ASSERT_NO_THROW(hw::depth2vertex(ctx, out, f.pyramid[l], f.K.level(l)));  // streams drained
        eval::merge(total, eval::compare_vertex(f.vertex[l], out));
      }
    }
    std::printf("depth2vertex, %s: %s\n", noisy ? "noisy" : "noise-free", describe(total).c_str());
    RecordProperty(noisy ? "noisy" : "noise_free", describe(total));
    SCOPED_TRACE(describe(total));
    EXPECT_GT(total.elements, 200000u);
    // Thesis target 0.09 %; measured 0.00024 % / 0.00023 %, max abs 1.7e-5 / 1.8e-5 m (coord_t's
    // 2^-16 m rounding of d and of each coordinate), no validity mismatches (a depth turns into
    // no point only below 7.6e-6 m).
    EXPECT_LE(total.mean_rel_error_pct, 0.09);
    EXPECT_LE(total.max_abs_error, 1e-4);
    EXPECT_LE(total.validity_mismatches, 10u);
  }
}

TEST(Depth2VertexHw, NoDepthGivesTheZeroPointExactly) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  Image<float> depth(16, 8, 0.0f);
  depth(3, 2) = 1.0f;
  Image<Vec3f> out;
  hw::depth2vertex(ctx, out, depth, Intrinsics{100.0f, 100.0f, 7.5f, 3.5f});
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x) {
      if (x == 3 && y == 2) continue;
      EXPECT_EQ(out(x, y).x, 0.0f);
      EXPECT_EQ(out(x, y).y, 0.0f);
      EXPECT_EQ(out(x, y).z, 0.0f);
    }
  EXPECT_EQ(out(3, 2).z, 1.0f);
}

TEST(Depth2VertexHw, FrontoParallelPlaneBackProjectsToItsPixelRays) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  // z = 2 m everywhere: v = 2 ((x - cx) / fx, (y - cy) / fy, 1), to coord_t's 15 um.
  const Intrinsics K{240.6f, 240.0f, 159.75f, 119.75f};
  const Image<float> depth(320, 240, 2.0f);
  Image<Vec3f> out;
  hw::depth2vertex(ctx, out, depth, K);
  for (int y = 0; y < 240; y += 7)
    for (int x = 0; x < 320; x += 7) {
      EXPECT_NEAR(out(x, y).x, 2.0 * (x - K.cx) / K.fx, 2e-5) << x << ", " << y;
      EXPECT_NEAR(out(x, y).y, 2.0 * (y - K.cy) / K.fy, 2e-5) << x << ", " << y;
      EXPECT_EQ(out(x, y).z, 2.0f);
    }
}

TEST(Depth2VertexHw, RejectsWhatTheDesignCannotDo) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  Image<Vec3f> out;
  EXPECT_THROW(hw::depth2vertex(ctx, out, Image<float>(8, 481, 1.0f), Intrinsics{100, 100, 4, 4}), InputError);
  EXPECT_THROW(hw::depth2vertex(ctx, out, Image<float>(8, 8, 1.0f), Intrinsics{0.5f, 100, 4, 4}), InputError);
  EXPECT_THROW(hw::depth2vertex(ctx, out, Image<float>(640, 8, 1.0f), Intrinsics{50, 100, 0, 4}), InputError);
}

}  // namespace
}  // namespace hf::test
