// synth -> TUM folder -> reader gives the synthetic frames back bit for bit.
#include <gtest/gtest.h>

#include "io/synthetic/synthetic.hpp"
#include "io/tum_writer.hpp"
#include "io_test_util.hpp"

namespace hf::io {
namespace {

TEST(SyntheticTumRoundTrip, ReaderGivesIdenticalFrames) {
  SyntheticOptions opts;
  opts.trajectory_path = std::string(HF_SHARED_DIR) + "/data/icl_nuim_lr2.gt.freiburg";
  SyntheticDataset synth(opts);
  test::TempDir dir("synth_roundtrip");
  write_tum_folder(dir.str("tum"), synth, 3);
  auto back = open_dataset(dir.str("tum"));
  ASSERT_EQ(back->size(), 3u);
  EXPECT_EQ(back->info().width, 640);
  EXPECT_EQ(back->info().height, 480);
  EXPECT_EQ(back->info().camera.fx, synth.info().camera.fx);
  EXPECT_EQ(back->info().camera.cy, synth.info().camera.cy);
  ASSERT_EQ(back->info().ground_truth.size(), synth.info().ground_truth.size());  // the whole path
  for (size_t i = 0; i < 3; ++i) {
    const DepthFrame a = synth.frame(i), b = back->frame(i);
    EXPECT_EQ(a.units_per_metre, b.units_per_metre);
    EXPECT_NEAR(a.timestamp_s, b.timestamp_s, 1e-6);
    EXPECT_EQ(a.depth.data, b.depth.data) << "frame " << i;
    EXPECT_TRUE(back->info().ground_truth[i].pose.isApprox(synth.info().ground_truth[i].pose, 1e-9));
  }
}

}  // namespace
}  // namespace hf::io
