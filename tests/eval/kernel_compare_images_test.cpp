// compare_depth / compare_vertex / compare_normal (src/eval/kernel_compare_images.cpp): what counts
// as an element, a validity mismatch and the relative error.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "eval/kernel_error.hpp"

namespace hf::eval {
namespace {

TEST(CompareDepth, MeanOverPixelsValidInBothAndMismatchesApart) {
  Image<float> ref(4, 1), test(4, 1);
  ref.data = {2.0f, 1.0f, 0.0f, 3.0f};
  test.data = {2.2f, 0.0f, 1.0f, 3.0f};
  const KernelError e = compare_depth(ref, test);
  EXPECT_EQ(e.elements, 2u);             // pixels 0 and 3
  EXPECT_EQ(e.validity_mismatches, 2u);  // pixel 1 (ref only), pixel 2 (test only)
  EXPECT_NEAR(e.mean_rel_error_pct, 100.0 * (0.2 / 2.0) / 2, 1e-4);
  EXPECT_NEAR(e.max_abs_error, 0.2, 1e-6);
}

TEST(CompareDepth, NonFiniteIsNeverData) {
  Image<float> ref(2, 1, 1.0f), test(2, 1, 1.0f);
  test(1, 0) = std::numeric_limits<float>::quiet_NaN();
  const KernelError e = compare_depth(ref, test);
  EXPECT_EQ(e.elements, 1u);
  EXPECT_EQ(e.validity_mismatches, 1u);
  EXPECT_EQ(e.mean_rel_error_pct, 0.0);
}

TEST(CompareVertex, ZeroPointIsNoPoint) {
  Image<Vec3f> ref(3, 1), test(3, 1);
  ref.data = {Vec3f{0, 0, 1}, Vec3f{0, 0, 0}, Vec3f{1, 0, 0}};  // (1, 0, 0): a point on z = 0 (raycast)
  test.data = {Vec3f{0, 0.03f, 1}, Vec3f{0, 0, 0}, Vec3f{0, 0, 0}};
  const KernelError e = compare_vertex(ref, test);
  EXPECT_EQ(e.elements, 1u);
  EXPECT_EQ(e.validity_mismatches, 1u);
  EXPECT_NEAR(e.mean_rel_error_pct, 3.0, 1e-4);
  EXPECT_NEAR(e.max_abs_error, 0.03, 1e-6);
}

TEST(CompareNormal, InvalidMarkerAndSizes) {
  Image<Vec3f> ref(2, 1), test(2, 1);
  ref.data = {Vec3f{0, 0, 1}, Vec3f{kInvalidNormal, 0, 0}};
  test.data = {Vec3f{kInvalidNormal, 0, 0}, Vec3f{kInvalidNormal, 0, 0}};
  const KernelError e = compare_normal(ref, test);
  EXPECT_EQ(e.elements, 0u);
  EXPECT_EQ(e.validity_mismatches, 1u);
  EXPECT_THROW(compare_normal(ref, Image<Vec3f>(3, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace hf::eval
