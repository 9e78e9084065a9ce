// check_pose (SLAMBench checkPoseKernel): tracking fails, and the pose reverts to old_pose, when
// sqrt(sum e^2 / inliers) > max_residual_rms or inliers / (w h) < track_threshold.
#include <gtest/gtest.h>

#include <cmath>

#include "hlsfusion/kernels.hpp"
#include "kernel_test_util.hpp"

namespace hf::test {
namespace {

ReduceSums sums_with(double rms_m, double inlier_fraction, int w = kW, int h = kH) {
  ReduceSums s;
  s.v[28] = std::round(inlier_fraction * w * h);
  s.v[0] = rms_m * rms_m * s.v[28];
  return s;
}

class CheckPose : public ScheduleTest {
 protected:
  const Pose old_pose = to_pose(translation(2, 2, 0));
  const Pose new_pose = to_pose(translation(2.01, 1.99, 0.02) * rotation(0.01, {0, 1, 0}));

  /// Runs check_pose from new_pose and asserts the pose is either kept or reverted, per `ok`.
  void expect(const ReduceSums& s, bool ok, const CheckPoseParams& p = {}) {
    Pose pose = new_pose;
    EXPECT_EQ(check_pose(pose, old_pose, s, kW, kH, p, GetParam()), ok)
        << "rms " << std::sqrt(s.v[0] / s.v[28]) << ", inliers " << s.v[28];
    ASSERT_TRUE(pose.allFinite()) << pose;
    EXPECT_EQ(pose, ok ? new_pose : old_pose) << pose;
  }
};

TEST_P(CheckPose, GoodTrackingKeepsPose) {
  expect(sums_with(0.005, 0.8), true);
  expect(sums_with(0.019, 0.16), true);
}

TEST_P(CheckPose, LargeResidualReverts) {
  expect(sums_with(0.021, 0.8), false);
  expect(sums_with(5.0, 0.9), false);
}

TEST_P(CheckPose, TooFewInliersReverts) {
  expect(sums_with(0.001, 0.14), false);
  expect(sums_with(0.0, 1.0 / (kW * kH)), false);
}

TEST_P(CheckPose, ZeroSumsRevertWithoutNaN) { expect(ReduceSums{}, false); }

TEST_P(CheckPose, ThresholdsAreParameters) {
  CheckPoseParams loose;
  loose.max_residual_rms_m = 0.05f;
  loose.track_threshold = 0.05f;
  expect(sums_with(0.04, 0.1), true, loose);
  CheckPoseParams strict;
  strict.max_residual_rms_m = 0.001f;
  strict.track_threshold = 0.9f;
  expect(sums_with(0.005, 0.8), false, strict);
}

TEST_P(CheckPose, InlierFractionUsesTheGivenImageSize) {
  // 3000 inliers are 3.9 % of 320x240 but 39 % of 160x120.
  Pose pose = new_pose;
  const ReduceSums s = sums_with(0.005, 3000.0 / (kW * kH));
  EXPECT_FALSE(check_pose(pose, old_pose, s, kW, kH, {}, GetParam()));
  pose = new_pose;
  EXPECT_TRUE(check_pose(pose, old_pose, s, kW / 2, kH / 2, {}, GetParam()));
  EXPECT_EQ(pose, new_pose);
}

HF_INSTANTIATE_SCHEDULES(CheckPose);

}  // namespace
}  // namespace hf::test
