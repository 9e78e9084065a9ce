// The fast schedule of track, reduce, the fused track_reduce, update_pose and check_pose against
// ref on real frame pairs of the noisy synthetic room sequence (frames 0, 300, 600 and the frame
// after each). The model maps are frame i's own level-0 vertex and normal maps in world
// coordinates (seen from its ground-truth pose); the current frame is frame i + 1, tracked from
// frame i's pose as the pipeline does, so the association meets real noise, holes, depth edges and
// a real inter-frame motion.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <sstream>
#include <vector>

#include "hlsfusion/config.hpp"
#include "hlsfusion/kernels.hpp"
#include "kernel_test_util.hpp"
#include "kernels/fast.hpp"
#include "kernels/ref.hpp"
#include "support/compare.hpp"
#include "support/synthetic_fixture.hpp"
#include "support/tracking_frames.hpp"

namespace hf::test {
namespace {

/// A TrackData pixel for images_near: "valid" means an inlier; the distance is the largest
/// difference of the error or a Jacobian entry. A type of this file's own, so that no other test
/// file's PixelTraits<TrackData> can clash with it.
struct TrackPx {
  TrackData d;
};

}  // namespace

template <>
struct PixelTraits<TrackPx> {
  static bool valid(const TrackPx& p) { return p.d.result == 1; }
  static double distance(const TrackPx& a, const TrackPx& b) {
    double m = std::fabs(static_cast<double>(a.d.error) - b.d.error);
    for (int i = 0; i < 6; ++i) m = std::max(m, std::fabs(static_cast<double>(a.d.J[i]) - b.d.J[i]));
    return m;
  }
  static std::string str(const TrackPx& p) {
    std::ostringstream s;
    s.precision(9);
    s << "{result " << p.d.result << ", e " << p.d.error << ", J";
    for (float j : p.d.J) s << " " << j;
    s << "}";
    return s.str();
  }
};

namespace {

Image<TrackPx> wrap(const Image<TrackData>& t) {
  Image<TrackPx> w(t.width, t.height);
  for (size_t i = 0; i < t.size(); ++i) w.data[i].d = t.data[i];
  return w;
}

/// Noisy frame pairs 0/1, 300/301, 600/601 (support/tracking_frames.hpp, as the hw tests use).
class FastTrackOnRealFrames : public ::testing::Test {
 protected:
  static const std::vector<TrackFramePair>& pairs() {
    static const std::vector<TrackFramePair> p = make_track_pairs(true, {0, 300, 600}, 1);
    return p;
  }
  static std::vector<Pose> poses(const TrackFramePair& p) { return p.poses(); }
};

/// Sums of |term| per reduce slot, from a track image: the scale of each sum's rounding error.
std::array<double, 32> magnitudes(const Image<TrackData>& t) {
  std::array<double, 32> m{};
  for (const TrackData& d : t.data) {
    if (d.result < 1) continue;
    double a[7] = {d.error, d.J[0], d.J[1], d.J[2], d.J[3], d.J[4], d.J[5]};
    int k = 0;
    for (int r = 0; r < 7; ++r)
      for (int c = r; c < 7; ++c) m[k++] += std::fabs(a[r] * a[c]);
  }
  return m;
}

/// Sums 0..27 within rel * (sum of |terms|) of ref's; the four counts exactly equal.
void expect_sums_near(const ReduceSums& got, const ReduceSums& want, const std::array<double, 32>& mag, double rel,
                      const std::string& what) {
  for (int k = 0; k < 28; ++k)
    EXPECT_NEAR(got.v[k], want.v[k], rel * mag[k] + 1e-300) << what << ": sum " << k;
  for (int k = 28; k < 32; ++k) EXPECT_EQ(got.v[k], want.v[k]) << what << ": count " << k;
}

// Every pixel's association does ref's float operations in ref's order, so codes, errors and
// Jacobians are expected to be identical. The tolerances leave room only for a compiler that
// contracts a multiply-add differently in one schedule (e.g. built with FMA): 1e-6 on e and J
// (float rounding of values ~1), and 1e-4 of the pixels (8 of 76800) flipping at a threshold.
TEST_F(FastTrackOnRealFrames, TrackEqualsRefPerPixel) {
  for (const TrackFramePair& fp : pairs()) {
    for (int l = 0; l < 3; ++l) {
      for (const Pose& pose : poses(fp)) {
        Image<TrackData> want, got;
        ref::track(want, fp.level[l].vertex, fp.level[l].normal, fp.model_vertex, fp.model_normal, pose,
                   fp.model_pose, fp.K, TrackParams{});
        track(got, fp.level[l].vertex, fp.level[l].normal, fp.model_vertex, fp.model_normal, pose, fp.model_pose,
              fp.K, TrackParams{}, Schedule::fast);
        const std::string what = "frame " + std::to_string(fp.index) + " level " + std::to_string(l);
        NearOptions opt;
        opt.max_fraction_mismatch = 1e-4;
        EXPECT_TRUE(images_near(wrap(got), wrap(want), 1e-6, opt)) << what;
        size_t code_diff = 0, inliers = 0;
        for (size_t i = 0; i < want.size(); ++i) {
          code_diff += got.data[i].result != want.data[i].result;
          inliers += want.data[i].result == 1;
        }
        EXPECT_LE(code_diff, want.size() / 10000) << what << ": result codes differ";
        EXPECT_GT(inliers, want.size() / 4) << what << ": the frame pair must associate";
      }
    }
  }
}

// Only the summation order differs from ref (rows summed in four lanes, then rows in order, all in
// double): the error bound is ~n * 1.1e-16 * sum |terms| (n = 76800: ~1e-11); 1e-9 leaves 100x.
TEST_F(FastTrackOnRealFrames, FusedSumsMatchRefTrackThenReduce) {
  for (const TrackFramePair& fp : pairs()) {
    for (int l = 0; l < 3; ++l) {
      for (const Pose& pose : poses(fp)) {
        Image<TrackData> t;
        ref::track(t, fp.level[l].vertex, fp.level[l].normal, fp.model_vertex, fp.model_normal, pose, fp.model_pose,
                   fp.K, TrackParams{});
        ReduceSums want, got;
        ref::reduce(want, t);
        Image<TrackData> scratch(3, 2);
        scratch(1, 1).result = 77;
        got.v.fill(-1.0);  // every sum must be overwritten
        track_reduce(got, scratch, fp.level[l].vertex, fp.level[l].normal, fp.model_vertex, fp.model_normal, pose,
                     fp.model_pose, fp.K, TrackParams{}, Schedule::fast);
        const std::string what = "frame " + std::to_string(fp.index) + " level " + std::to_string(l);
        expect_sums_near(got, want, magnitudes(t), 1e-9, what);
        EXPECT_GT(want.inliers(), 0) << what;
        // The fused kernel writes no per-pixel image (kernels.hpp): the scratch is untouched.
        EXPECT_EQ(scratch.width, 3);
        EXPECT_EQ(scratch(1, 1).result, 77);
      }
    }
  }
}

// Same bound as the fused sums: fast::reduce only reorders double additions.
TEST_F(FastTrackOnRealFrames, ReduceMatchesRef) {
  for (const TrackFramePair& fp : pairs()) {
    for (const Pose& pose : poses(fp)) {
      Image<TrackData> t;
      ref::track(t, fp.level[0].vertex, fp.level[0].normal, fp.model_vertex, fp.model_normal, pose, fp.model_pose,
                 fp.K, TrackParams{});
      // Garbage in the failed pixels must not be summed.
      for (TrackData& d : t.data)
        if (d.result < 1) {
          d.error = 1e3f;
          for (float& j : d.J) j = -7.0f;
        }
      ReduceSums want, got;
      ref::reduce(want, t);
      got.v.fill(-1.0);
      reduce(got, t, Schedule::fast);
      expect_sums_near(got, want, magnitudes(t), 1e-9, "frame " + std::to_string(fp.index));
    }
  }
}

// Both group a row's sums by pixel position (reduce_rows.hpp), whichever path computes them, so
// reducing fast::track's image gives the fused kernel's sums exactly.
TEST_F(FastTrackOnRealFrames, ReduceOfTrackEqualsFusedSums) {
  for (const TrackFramePair& fp : pairs()) {
    for (int l = 0; l < 3; ++l) {
      Image<TrackData> t;
      fast::track(t, fp.level[l].vertex, fp.level[l].normal, fp.model_vertex, fp.model_normal, fp.true_pose,
                  fp.model_pose, fp.K, TrackParams{});
      ReduceSums fused, reduced;
      fast::reduce(reduced, t);
      fast::track_reduce(fused, fp.level[l].vertex, fp.level[l].normal, fp.model_vertex, fp.model_normal, fp.true_pose,
                         fp.model_pose, fp.K, TrackParams{});
      EXPECT_GT(fused.inliers(), 100) << "frame " << fp.index << " level " << l;
      for (int k = 0; k < 32; ++k) EXPECT_EQ(reduced.v[k], fused.v[k]) << "frame " << fp.index << " level " << l << " sum " << k;
    }
  }
}

/// Runs `fn` with n OpenMP threads and restores the previous setting.
template <class F>
void run_with_threads(int n, F fn) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(n);
  fn();
  omp_set_num_threads(before);
}

// Rows are summed into their own slots and added in row order, so the sums are bit-identical for
// any thread count (no tolerance).
TEST_F(FastTrackOnRealFrames, SumsDoNotDependOnThreadCount) {
  const TrackFramePair& fp = pairs()[1];
  const TrackLevel& L = fp.level[0];
  Image<TrackData> t;
  ref::track(t, L.vertex, L.normal, fp.model_vertex, fp.model_normal, fp.true_pose, fp.model_pose, fp.K, TrackParams{});
  ReduceSums fused[3], reduced[3];
  const int threads[3] = {1, 2, 3};
  for (int i = 0; i < 3; ++i) {
    run_with_threads(threads[i], [&] {
      fast::track_reduce(fused[i], L.vertex, L.normal, fp.model_vertex, fp.model_normal, fp.true_pose, fp.model_pose,
                         fp.K, TrackParams{});
      fast::reduce(reduced[i], t);
    });
  }
  for (int i = 1; i < 3; ++i) {
    for (int k = 0; k < 32; ++k) {
      EXPECT_EQ(fused[i].v[k], fused[0].v[k]) << "track_reduce sum " << k << " with " << threads[i] << " threads";
      EXPECT_EQ(reduced[i].v[k], reduced[0].v[k]) << "reduce sum " << k << " with " << threads[i] << " threads";
    }
  }
}

/// Rotation angle of a^-1 b (radians) and the distance between their translations (metres).
void pose_distance(const Pose& a, const Pose& b, double& angle_rad, double& dist_m) {
  const Eigen::Matrix3d R = a.topLeftCorner<3, 3>().cast<double>().transpose() * b.topLeftCorner<3, 3>().cast<double>();
  angle_rad = Eigen::AngleAxisd(R).angle();
  dist_m = (a.topRightCorner<3, 1>() - b.topRightCorner<3, 1>()).cast<double>().norm();
}

/// 10 ICP iterations on level 0 from the model frame's pose, as the pipeline runs them (stopping
/// when update_pose reports convergence). Returns the iterations run.
int icp_level0(Schedule s, const TrackFramePair& fp, Pose& pose, ReduceSums& sums) {
  Image<TrackData> scratch;
  const TrackLevel& L = fp.level[0];
  for (int it = 0; it < 10; ++it) {
    if (s == Schedule::ref) {
      track(scratch, L.vertex, L.normal, fp.model_vertex, fp.model_normal, pose, fp.model_pose, fp.K, TrackParams{}, s);
      reduce(sums, scratch, s);
    } else {
      track_reduce(sums, scratch, L.vertex, L.normal, fp.model_vertex, fp.model_normal, pose, fp.model_pose, fp.K,
                   TrackParams{}, s);
    }
    if (update_pose(pose, sums, UpdatePoseParams{}, s)) return it + 1;
  }
  return 10;
}

// The fused sums differ from ref's by ~1e-13 relative, so the two ICP runs take (almost) the same
// steps; 1e-5 m / 1e-5 rad is two orders below the motion between frames and the ICP threshold.
TEST_F(FastTrackOnRealFrames, IcpConvergesToRefPose) {
  for (const TrackFramePair& fp : pairs()) {
    Pose ref_pose = fp.model_pose, fast_pose = fp.model_pose;
    ReduceSums ref_sums, fast_sums;
    const int ref_it = icp_level0(Schedule::ref, fp, ref_pose, ref_sums);
    const int fast_it = icp_level0(Schedule::fast, fp, fast_pose, fast_sums);
    const std::string what = "frame " + std::to_string(fp.index);
    EXPECT_EQ(fast_it, ref_it) << what;
    double angle, dist;
    pose_distance(fast_pose, ref_pose, angle, dist);
    EXPECT_LT(dist, 1e-5) << what;
    EXPECT_LT(angle, 1e-5) << what;
    // ICP must have moved: otherwise equal poses would prove nothing.
    pose_distance(ref_pose, fp.model_pose, angle, dist);
    EXPECT_GT(dist + angle, 1e-4) << what << ": ICP did not move from its start";
    // check_pose runs the same decision in both schedules, on the last sums.
    Pose ref_checked = ref_pose, fast_checked = fast_pose;
    const bool ref_ok = check_pose(ref_checked, fp.model_pose, ref_sums, 320, 240, CheckPoseParams{}, Schedule::ref);
    const bool fast_ok =
        check_pose(fast_checked, fp.model_pose, fast_sums, 320, 240, CheckPoseParams{}, Schedule::fast);
    EXPECT_EQ(fast_ok, ref_ok) << what;
  }
}

// update_pose and check_pose of the fast schedule are ref's one shared step: identical results.
TEST_F(FastTrackOnRealFrames, UpdateAndCheckPoseEqualRef) {
  const TrackFramePair& fp = pairs()[2];
  const TrackLevel& L = fp.level[0];
  ReduceSums sums;
  Image<TrackData> t;
  ref::track(t, L.vertex, L.normal, fp.model_vertex, fp.model_normal, fp.model_pose, fp.model_pose, fp.K,
             TrackParams{});
  ref::reduce(sums, t);
  Pose a = fp.model_pose, b = fp.model_pose;
  EXPECT_EQ(update_pose(b, sums, UpdatePoseParams{}, Schedule::fast), update_pose(a, sums, UpdatePoseParams{}));
  EXPECT_TRUE(a == b) << "ref\n" << a << "\nfast\n" << b;
  EXPECT_FALSE(a == fp.model_pose) << "the step must move the pose";
  // A rejected frame (threshold above any residual check: 100 % of pixels required) reverts.
  CheckPoseParams strict;
  strict.track_threshold = 1.01f;
  Pose c = a, d = a;
  EXPECT_FALSE(check_pose(c, fp.model_pose, sums, 320, 240, strict, Schedule::fast));
  EXPECT_FALSE(check_pose(d, fp.model_pose, sums, 320, 240, strict, Schedule::ref));
  EXPECT_TRUE(c == fp.model_pose);
  EXPECT_TRUE(c == d);
}

TEST(FastTrackInput, MismatchedMapSizesAreInputErrors) {
  const Image<Vec3f> v(8, 6, Vec3f{0, 0, 1}), n(8, 6, Vec3f{0, 0, -1}), small(4, 6, Vec3f{0, 0, -1});
  Image<TrackData> out;
  ReduceSums s;
  const Intrinsics K{10, 10, 3.5f, 2.5f};
  EXPECT_THROW(fast::track(out, v, small, v, n, Pose::Identity(), Pose::Identity(), K, {}), InputError);
  EXPECT_THROW(fast::track(out, v, n, v, small, Pose::Identity(), Pose::Identity(), K, {}), InputError);
  EXPECT_THROW(fast::track_reduce(s, v, small, v, n, Pose::Identity(), Pose::Identity(), K, {}), InputError);
  EXPECT_THROW(fast::track_reduce(s, v, n, small, n, Pose::Identity(), Pose::Identity(), K, {}), InputError);
  Image<TrackData> broken(4, 4);
  broken.data.resize(3);
  EXPECT_THROW(fast::reduce(s, broken), InputError);
  // Well-formed input of the same sizes runs.
  EXPECT_NO_THROW(fast::track_reduce(s, v, n, v, n, Pose::Identity(), Pose::Identity(), K, {}));
  EXPECT_EQ(s.inliers(), 48);  // every point sits on the model's (identical) point
}

}  // namespace
}  // namespace hf::test
