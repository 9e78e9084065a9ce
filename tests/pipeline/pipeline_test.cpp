// End-to-end tests of the KinectFusion loop on the synthetic room sequence.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <random>
#include <vector>

#include "eval/trajectory_error.hpp"
#include "hlsfusion/pipeline.hpp"
#include "support/synthetic_fixture.hpp"

namespace hf {
namespace {

struct RunResult {
  Trajectory trajectory;
  int tracked = 0, track_attempts_after_bootstrap = 0, tracked_after_bootstrap = 0;
  std::vector<bool> frame_tracked;  ///< per frame: tracking ran and was accepted
  hw::HwCounters hw_counts;  ///< the pipeline's own hw context after the run
};

/// One pipeline per schedule, schedule k over the first frames[k] frames; each frame read (for the
/// synthetic sequence: rendered) once and given to every pipeline still running.
std::vector<RunResult> run_frames(io::Dataset& data, const Config& cfg, const std::vector<size_t>& frames,
                                  const std::vector<Schedule>& schedules) {
  std::vector<std::unique_ptr<Pipeline>> pipelines;
  for (const Schedule s : schedules) pipelines.push_back(std::make_unique<Pipeline>(cfg, ScheduleTable(s)));
  std::vector<RunResult> results(schedules.size());
  const size_t n = *std::max_element(frames.begin(), frames.end());
  for (size_t i = 0; i < n; ++i) {
    const DepthFrame f = data.frame(i);
    for (size_t k = 0; k < pipelines.size(); ++k) {
      if (i >= frames[k]) continue;
      RunResult& r = results[k];
      const FrameResult fr = pipelines[k]->process(f);
      EXPECT_TRUE(fr.pose.allFinite()) << "frame " << i << ", schedule " << schedule_name(schedules[k]);
      r.trajectory.push_back({f.timestamp_s, fr.pose.cast<double>()});
      r.tracked += fr.track.ok;
      r.frame_tracked.push_back(fr.track.ok);
      // Frames 0..3 have no model to track against yet (raycast starts at frame 3).
      if (i >= 4 && fr.track.ran) {
        ++r.track_attempts_after_bootstrap;
        r.tracked_after_bootstrap += fr.track.ok;
      }
    }
  }
  for (size_t k = 0; k < pipelines.size(); ++k) results[k].hw_counts = pipelines[k]->hw_context().counters;
  return results;
}

RunResult run_frames(io::Dataset& data, const Config& cfg, size_t n, Schedule schedule = Schedule::ref) {
  return run_frames(data, cfg, std::vector<size_t>{n}, std::vector<Schedule>{schedule}).front();
}

TEST(Pipeline, StaticCameraStaysWithinOneMillimetre) {
  io::SyntheticDataset lr2(test::synthetic_options(false));
  const std::string path =
      (std::filesystem::temp_directory_path() / ("hf_static_" + std::to_string(::getpid()) + ".txt")).string();
  // A view across the room at ~2 m mean depth (frame 800), where Kinect noise is moderate.
  test::write_static_trajectory(path, 30, lr2.info().ground_truth[800]);
  io::SyntheticDataset data(test::synthetic_options(true, path));  // noisy sensor, still camera
  Config cfg = test::config_for(data.info());
  cfg.tracking_rate = cfg.integration_rate = 1;
  // 1.6 cm voxels (4 m volume, the view's frustum fits with the camera at the front face): with
  // the default 3 cm voxels the model's own discretisation error is ~1 mm (measured 1.2 mm after
  // 30 frames, also without noise), which would hide what this test is about.
  cfg.volume_size_m = 4.0f;
  cfg.init_pose = Eigen::Vector3f(0.5f, 0.5f, 0.0f);
  const RunResult r = run_frames(data, cfg, 30);
  std::filesystem::remove(path);
  const Eigen::Vector3d start = r.trajectory.front().pose.topRightCorner<3, 1>();
  for (const auto& tp : r.trajectory) {
    EXPECT_LT((tp.pose.topRightCorner<3, 1>() - start).norm(), 1e-3) << "t=" << tp.timestamp_s;
    const Eigen::AngleAxisd rot(Eigen::Matrix3d(tp.pose.topLeftCorner<3, 3>()));
    EXPECT_LT(rot.angle(), 1e-3) << "t=" << tp.timestamp_s;
  }
  EXPECT_EQ(r.tracked_after_bootstrap, r.track_attempts_after_bootstrap);
}

TEST(Pipeline, NoiseFreeShortRunTracksEveryFrame) {
  io::SyntheticDataset data(test::synthetic_options(false));
  Config cfg = test::config_for(data.info());
  cfg.tracking_rate = cfg.integration_rate = 1;
  const RunResult r = run_frames(data, cfg, 40);
  EXPECT_EQ(r.tracked_after_bootstrap, r.track_attempts_after_bootstrap);
  EXPECT_EQ(r.track_attempts_after_bootstrap, 36);
  const eval::AteResult a = eval::ate(r.trajectory, data.info().ground_truth);
  EXPECT_EQ(a.matched, 40u);
  EXPECT_LT(a.rmse_m, 0.01);
}

// The thesis configuration (ratio 2, 256^3 over 8 m, rates 2) on the default noisy sequence.
// Measured (docs/RESULTS.md): ATE rmse 7.0-7.1 mm over these 240 frames for seeds 42, 7 and 1234,
// every tracking attempt after the bootstrap accepted. The bound, 15 mm, is half a voxel
// (31 mm voxels): beyond it the model itself would be misregistered, and it leaves room for
// compiler/platform differences in float rounding without hiding a real regression (a broken
// kernel gives decimetres, see the garbage-frame test).
// ref, fast and hw in one test over the same rendered frames: ctest runs every test in a process
// of its own, so three tests would each redo ref's 240 frames (a minute of CI's two cores apiece)
// and render the 240 noisy frames again (half of a ref run). hw runs the first 120 of them (60
// trackings and integrations, every kernel C-simulated in fixed point inside the loop): its
// C-simulation was most of this test's time, the longest of the suite.
TEST(Pipeline, DefaultNoisyRunAndTheFastAndHwSchedulesTrackLikeRef) {
  constexpr size_t kFrames = 240, kHwFrames = 120;
  io::SyntheticDataset data(test::synthetic_options(true));
  const std::vector<RunResult> runs = run_frames(data, test::config_for(data.info()), {kFrames, kFrames, kHwFrames},
                                                 {Schedule::ref, Schedule::fast, Schedule::hw});
  const RunResult &ref = runs[0], &fast = runs[1], &hw = runs[2];
  auto ate_of = [&](const Trajectory& t) {
    const eval::AteResult a = eval::ate(t, data.info().ground_truth);
    EXPECT_EQ(a.matched, t.size());
    return a;
  };
  const eval::AteResult ref_ate = ate_of(ref.trajectory);
  {
    SCOPED_TRACE("ref stays under the ATE bound");
    EXPECT_EQ(ref.trajectory.size(), kFrames);
    EXPECT_EQ(ref.track_attempts_after_bootstrap, 118);
    EXPECT_EQ(ref.tracked_after_bootstrap, ref.track_attempts_after_bootstrap);
    EXPECT_LT(ref_ate.rmse_m, 0.015);
    EXPECT_LT(ref_ate.max_m, 0.04);
  }
  {
    // Every fast kernel but track_reduce's sum order is ref's bit for bit (docs/kernels.md); those
    // last-bit differences of the sums do not survive update_pose's solve into a float pose, so
    // the whole trajectory is ref's (880 frames on three seeds the same, docs/kernels.md).
    SCOPED_TRACE("issues 4 and 11: fast follows ref's trajectory pose for pose");
    EXPECT_EQ(fast.tracked, ref.tracked);
    ASSERT_EQ(fast.trajectory.size(), ref.trajectory.size());
    size_t differing = 0;
    for (size_t i = 0; i < ref.trajectory.size(); ++i)
      differing += !(fast.trajectory[i].pose == ref.trajectory[i].pose);
    EXPECT_EQ(differing, 0u) << "poses differing from ref's";
    EXPECT_EQ(ate_of(fast.trajectory).rmse_m, ref_ate.rmse_m);
  }
  {
    SCOPED_TRACE("issue 3: every kernel in hw (C-simulated fixed point) changes ATE by < 10 %, loses no frame");
    ASSERT_EQ(hw.trajectory.size(), kHwFrames);
    const Trajectory ref_part(ref.trajectory.begin(), ref.trajectory.begin() + kHwFrames);
    const int ref_part_tracked = static_cast<int>(
        std::count(ref.frame_tracked.begin(), ref.frame_tracked.begin() + kHwFrames, true));
    EXPECT_GE(hw.tracked, ref_part_tracked);
    // The counts are each pipeline's own: one mm2m_sample per frame in hw, nothing in ref's run.
    EXPECT_EQ(hw.hw_counts.calls[static_cast<int>(Kernel::mm2m_sample)], kHwFrames);
    EXPECT_GT(hw.hw_counts.raycast_steps, 0u);
    EXPECT_EQ(ref.hw_counts.calls[static_cast<int>(Kernel::mm2m_sample)], 0u);
    const double ref_part_ate = ate_of(ref_part).rmse_m, hw_ate = ate_of(hw.trajectory).rmse_m;
    EXPECT_NEAR(hw_ate, ref_part_ate, 0.10 * ref_part_ate) << "ref " << ref_part_ate << " m, hw " << hw_ate << " m";
    std::printf("over the first %zu frames: ATE rmse ref %.5f m, hw %.5f m; tracked ref %d, hw %d\n", kHwFrames,
                ref_part_ate, hw_ate, ref_part_tracked, hw.tracked);
  }
}

TEST(Pipeline, GarbageFramesRevertThePoseAndTheRunGoesOn) {
  io::SyntheticDataset data(test::synthetic_options(true));
  Config cfg = test::config_for(data.info());
  cfg.tracking_rate = cfg.integration_rate = 1;
  Pipeline p(cfg);
  for (size_t i = 0; i < 8; ++i) p.process(data.frame(i));
  const Pose before = p.pose();
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> any(0, 65535);
  for (int g = 0; g < 6; ++g) {
    DepthFrame f = data.frame(8);
    for (auto& d : f.depth.data) d = g < 3 ? 0 : static_cast<uint16_t>(any(rng));  // all zero, then pure noise
    const FrameResult r = p.process(f);
    EXPECT_TRUE(r.track.ran);
    EXPECT_FALSE(r.track.ok) << "garbage frame " << g;
    EXPECT_FALSE(r.integrate.ran) << "garbage frame " << g;
    EXPECT_TRUE(r.pose.allFinite());
    EXPECT_TRUE(r.pose.isApprox(before, 0)) << "garbage frame " << g << " moved the pose";
  }
  int tracked = 0;
  for (size_t i = 8; i < 14; ++i) tracked += p.process(data.frame(i)).track.ok;
  EXPECT_EQ(tracked, 6) << "tracking did not recover after the garbage";
}

TEST(Pipeline, RejectsFramesOfTheWrongSize) {
  Config cfg;
  Pipeline p(cfg);
  DepthFrame f;
  f.depth = Image<uint16_t>(320, 240, 1000);
  EXPECT_THROW(p.process(f), InputError);
}

TEST(Pipeline, RejectsImpossibleConfigs) {
  Config c;
  c.volume_resolution = 0;
  EXPECT_THROW(Pipeline{c}, InputError);
  c = Config();
  c.mu_m = -0.1f;
  EXPECT_THROW(Pipeline{c}, InputError);
  c = Config();
  c.compute_ratio = 3;
  EXPECT_THROW(Pipeline{c}, InputError);
  c = Config();
  c.input_width = 100;  // ratio 2 -> 50, not divisible by 4 for the pyramid
  EXPECT_THROW(Pipeline{c}, InputError);
}

}  // namespace
}  // namespace hf
