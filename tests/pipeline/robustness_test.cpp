// The frame loop against garbage frames between good ones, configurations a schedule cannot run,
// saved maps continued, and thread-count independence of the fast schedule.
#include <gtest/gtest.h>
#include <omp.h>

#include <nlohmann/json.hpp>
#include <random>

#include "hlsfusion/pipeline.hpp"
#include "io/volume_file.hpp"
#include "support/synthetic_fixture.hpp"

namespace hf {
namespace {

Config small_config(const io::DatasetInfo& info) {
  Config c = test::config_for(info);
  c.compute_ratio = 4;
  c.volume_resolution = 128;
  c.tracking_rate = c.integration_rate = 1;
  return c;
}

DepthFrame filled(const DepthFrame& like, uint16_t value) {
  DepthFrame f = like;
  std::fill(f.depth.data.begin(), f.depth.data.end(), value);
  return f;
}

// Zeros (a covered sensor), the maximum raw value (65535 units: 13 m at TUM's scale) and uniform
// random values: tracking must report them lost, keep a finite pose, and lock on again when good
// frames return near the last pose.
TEST(Robustness, GarbageFramesAreLostThenTrackingRecovers) {
  io::SyntheticDataset data(test::synthetic_options(true));
  Pipeline p(small_config(data.info()), ScheduleTable(Schedule::fast));
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> any(0, 65535);
  int recovered = 0, after = 0;
  for (size_t i = 0; i < 32; ++i) {
    DepthFrame f = data.frame(i);
    const bool garbage = i >= 20 && i < 23;
    if (i == 20) f = filled(f, 0);
    if (i == 21) f = filled(f, 65535);
    if (i == 22)
      for (uint16_t& d : f.depth.data) d = static_cast<uint16_t>(any(rng));
    const Pose before = p.pose();
    const FrameResult r = p.process(f);
    ASSERT_TRUE(r.pose.allFinite()) << "frame " << i;
    if (garbage) {
      EXPECT_TRUE(r.track.ran) << "frame " << i;
      EXPECT_FALSE(r.track.ok) << "frame " << i << " was garbage but tracked";
      EXPECT_FALSE(r.integrate.ran) << "frame " << i << " was garbage but integrated";
      EXPECT_TRUE(r.pose.isApprox(before)) << "a lost frame moved the pose, frame " << i;
    }
    if (i >= 24) {
      ++after;
      recovered += r.track.ok;
    }
  }
  EXPECT_EQ(recovered, after) << "tracking did not come back after the garbage frames";
}

TEST(Robustness, AFrameOfAnotherSizeIsAnInputErrorNotACrash) {
  io::SyntheticDataset data(test::synthetic_options(false));
  Pipeline p(small_config(data.info()));
  DepthFrame f = data.frame(0);
  f.depth = Image<uint16_t>(320, 240, 1000);
  EXPECT_THROW(p.process(f), InputError);
  EXPECT_TRUE(p.process(data.frame(0)).pose.allFinite());  // and the pipeline goes on
}

TEST(Robustness, UnsupportedConfigurationIsRejectedAtStartNamingTheParameter) {
  Config c;
  c.compute_ratio = 1;
  c.input_width = 1280;
  c.input_height = 960;
  try {
    Pipeline p(c, ScheduleTable(Schedule::hw));
    FAIL() << "a 1280x960 compute size was accepted for hw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hw raycast: compute size 1280x960 exceeds the design's maximum 640x480"),
              std::string::npos)
        << e.what();
  }
  c = Config{};
  c.bilateral_radius = 3;  // ref and fast have 7x7, hw does not
  EXPECT_NO_THROW(Pipeline(c, ScheduleTable(Schedule::fast)));
  EXPECT_THROW(Pipeline(c, ScheduleTable(Schedule::hw)), InputError);
  ScheduleTable mixed(Schedule::fast);
  mixed[Kernel::bilateral_filter] = Schedule::hw;
  try {
    Pipeline p(c, mixed);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bilateral_radius"), std::string::npos) << e.what();
  }
  c = Config{};
  c.bilateral_e_delta_m = 0.001f;  // below hw bf_inv_t's range
  EXPECT_THROW(Pipeline(c, mixed), InputError);
  c = Config{};
  c.volume_resolution = 1024;  // above hw integrate's and raycast's 512
  mixed[Kernel::integrate] = Schedule::hw;
  EXPECT_THROW(Pipeline(c, mixed), InputError);
}

// The same unsupported parameter is the same error class in every schedule, called directly.
TEST(Robustness, AnUnsupportedBilateralRadiusIsAnInputErrorInEverySchedule) {
  const Image<float> in(64, 48, 1.0f);
  Image<float> out;
  for (Schedule s : {Schedule::ref, Schedule::fast, Schedule::hw})
    EXPECT_THROW(bilateral_filter(out, in, BilateralParams{4, 4.0f, 0.1f}, s), InputError) << schedule_name(s);
  EXPECT_THROW(bilateral_filter(out, in, BilateralParams{3, 4.0f, 0.1f}, Schedule::hw), InputError);
}

// Numbers a config file holds must fit their fields (the JSON config fuzz target found a
// radius of 1e14 cast to int, undefined behaviour, before this check).
TEST(Robustness, ConfigNumbersOutOfRangeAreNamed) {
  for (const char* text : {R"({"bilateral_radius": 99999552965164})", R"({"mu_m": 1e300})",
                           R"({"camera": [1e39, 1, 1, 1]})", R"({"pyramid_iterations": [10, 5, 4.5]})",
                           R"({"volume_resolution": -1e12})"}) {
    Config c;
    try {
      from_json(nlohmann::json::parse(text), c);
      ADD_FAILURE() << text << " was accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_TRUE(m.find("out of range") != std::string::npos || m.find("integer") != std::string::npos) << m;
    }
  }
}

uint64_t volume_checksum(const Volume& v) {
  return io::fnv1a64(reinterpret_cast<const uint8_t*>(v.voxels.data()), v.voxels.size() * sizeof(Voxel));
}

// OpenMP must not change the result: fast's trajectory and volume bit for bit the same for 1,
// 2 and 4 threads.
TEST(Robustness, FastIsIdenticalForOneTwoAndFourThreads) {
  io::SyntheticDataset data(test::synthetic_options(true));
  Config c = small_config(data.info());
  std::vector<DepthFrame> frames;
  for (size_t i = 0; i < 16; ++i) frames.push_back(data.frame(i));
  std::vector<std::vector<Pose>> poses;
  std::vector<uint64_t> sums;
  const int saved = omp_get_max_threads();
  for (int threads : {1, 2, 4}) {
    omp_set_num_threads(threads);
    Pipeline p(c, ScheduleTable(Schedule::fast));
    poses.emplace_back();
    for (const DepthFrame& f : frames) poses.back().push_back(p.process(f).pose);
    sums.push_back(volume_checksum(p.volume()));
  }
  omp_set_num_threads(saved);
  for (size_t t = 1; t < sums.size(); ++t) {
    EXPECT_EQ(sums[t], sums[0]) << "volume differs with " << (1 << t) << " threads";
    for (size_t i = 0; i < frames.size(); ++i)
      EXPECT_TRUE(poses[t][i] == poses[0][i]) << "pose of frame " << i << " differs with " << (1 << t) << " threads";
  }
}

// A map saved after frame N and loaded into a new pipeline continues tracking from frame N on as
// the uninterrupted run does (no bootstrap integration of unknown poses).
TEST(Robustness, ALoadedMapContinuesTheRun) {
  io::SyntheticDataset data(test::synthetic_options(true));
  const Config c = small_config(data.info());
  std::vector<DepthFrame> frames;
  for (size_t i = 0; i < 24; ++i) frames.push_back(data.frame(i));
  Pipeline whole(c, ScheduleTable(Schedule::fast));
  std::vector<Pose> whole_poses;
  for (const DepthFrame& f : frames) whole_poses.push_back(whole.process(f).pose);

  Pipeline first(c, ScheduleTable(Schedule::fast));
  for (size_t i = 0; i < 12; ++i) first.process(frames[i]);
  const std::vector<uint8_t> bytes = io::encode_volume(first.volume(), first.pose());
  io::SavedMap map = io::decode_volume(bytes.data(), bytes.size(), "memory");
  Pipeline second(c, ScheduleTable(Schedule::fast));
  second.load_map(std::move(map.volume), map.pose);
  for (size_t i = 12; i < frames.size(); ++i) {
    const FrameResult r = second.process(frames[i]);
    EXPECT_TRUE(r.track.ok) << "frame " << i;
    // Same map, same pose, same frames: the continued run follows the uninterrupted one.
    EXPECT_LT((r.pose.topRightCorner<3, 1>() - whole_poses[i].topRightCorner<3, 1>()).norm(), 1e-3) << "frame " << i;
  }
  Config other = c;
  other.volume_resolution = 64;
  Pipeline wrong(other);
  map = io::decode_volume(bytes.data(), bytes.size(), "memory");
  EXPECT_THROW(wrong.load_map(std::move(map.volume), map.pose), InputError);
}

}  // namespace
}  // namespace hf
