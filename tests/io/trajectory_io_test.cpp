// TUM trajectory files: round trip, the shared ICL-NUIM trajectory, and malformed lines.
#include "io/trajectory_io.hpp"

#include "io/io_test_util.hpp"

namespace hf::io::test {
namespace {

Trajectory random_trajectory(int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Trajectory traj;
  for (int i = 0; i < n; ++i) {
    Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
    q.normalize();
    TimedPose p;
    p.timestamp_s = 1305031102.175304 + i * 0.033333;  // TUM-sized stamps, 6 decimals
    p.pose.topLeftCorner<3, 3>() = q.toRotationMatrix();
    p.pose.topRightCorner<3, 1>() = Eigen::Vector3d(u(rng), 10 * u(rng), 1e-3 * u(rng));
    traj.push_back(p);
  }
  return traj;
}

TEST(TrajectoryIo, RoundTripKeepsPosesTo1e9) {
  TempDir dir("traj");
  const Trajectory traj = random_trajectory(50, 5);
  write_tum_trajectory(dir.str("t.txt"), traj);
  const Trajectory back = read_tum_trajectory(dir.str("t.txt"));
  ASSERT_EQ(back.size(), traj.size());
  for (size_t i = 0; i < traj.size(); ++i) {
    EXPECT_NEAR(back[i].timestamp_s, traj[i].timestamp_s, 1e-6) << i;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) {
        const double a = traj[i].pose(r, c), b = back[i].pose(r, c);
        EXPECT_LE(std::fabs(a - b), 1e-9 * std::max(1.0, std::fabs(a))) << i << " (" << r << "," << c << ")";
      }
    }
  }
}

TEST(TrajectoryIo, WritesQuaternionWithNonNegativeW) {
  TempDir dir("traj");
  TimedPose p;
  p.pose.topLeftCorner<3, 3>() = Eigen::AngleAxisd(3.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  write_tum_trajectory(dir.str("t.txt"), {p});
  std::ifstream in(dir.str("t.txt"));
  std::string line;
  while (std::getline(in, line) && line[0] == '#') {
  }
  std::istringstream fields(line);
  double v[8];
  for (double& x : v) fields >> x;
  ASSERT_TRUE(fields);
  EXPECT_GE(v[7], 0.0);
  EXPECT_NEAR(v[6], std::sin(1.5), 1e-9);
}

TEST(TrajectoryIo, ReadNormalisesTheQuaternion) {
  TempDir dir("traj");
  write_text(dir.path() / "t.txt", "# comment\n\n0.5 1 2 3 0 0 0 2\n1.5,4,5,6,0,0,3,0\r\n");
  const Trajectory t = read_tum_trajectory(dir.str("t.txt"));
  ASSERT_EQ(t.size(), 2u);
  EXPECT_TRUE(t[0].pose.isApprox(Eigen::Matrix4d(Eigen::Affine3d(Eigen::Translation3d(1, 2, 3)).matrix())));
  EXPECT_NEAR(t[1].pose(0, 0), -1.0, 1e-12);  // 180 degrees about z
  EXPECT_DOUBLE_EQ(t[1].timestamp_s, 1.5);
}

TEST(TrajectoryIo, ReadsTheSharedIclNuimTrajectory) {
  const std::string path = HF_SHARED_DIR "/data/icl_nuim_lr2.gt.freiburg";
  const Trajectory t = read_tum_trajectory(path);
  ASSERT_EQ(t.size(), 880u);
  EXPECT_DOUBLE_EQ(t[0].timestamp_s, 1.0);
  EXPECT_DOUBLE_EQ(t[879].timestamp_s, 880.0);
  EXPECT_NEAR(t[0].pose(0, 3), 0.0, 1e-12);
  EXPECT_NEAR(t[0].pose(1, 3), 0.0, 1e-12);
  EXPECT_NEAR(t[0].pose(2, 3), -2.25, 1e-12);
  EXPECT_TRUE((t[0].pose.topLeftCorner<3, 3>().isIdentity(1e-12)));
  for (const TimedPose& p : t) {
    const Eigen::Matrix3d r = p.pose.topLeftCorner<3, 3>();
    EXPECT_TRUE((r * r.transpose()).isIdentity(1e-9));
  }
}

TEST(TrajectoryIo, MalformedLinesNameFileAndLine) {
  TempDir dir("traj");
  const std::string f = dir.str("t.txt");
  const std::string good = "0 0 0 0 0 0 0 1\n";
  write_text(f, good + "1 0 0 0 0 0 1\n");
  EXPECT_TRUE(fails_naming([&] { read_tum_trajectory(f); }, {f + ":2:", "expected 8 fields", "got 7"}));
  write_text(f, good + good + "# c\n2 0 zero 0 0 0 0 1\n");
  EXPECT_TRUE(fails_naming([&] { read_tum_trajectory(f); }, {f + ":4:", "ty 'zero' is not a number"}));
  write_text(f, "1 0 0 nan 0 0 0 1\n");
  EXPECT_TRUE(fails_naming([&] { read_tum_trajectory(f); }, {f + ":1:", "not finite"}));
  write_text(f, "1 0 0 0 0 0 0 1e999\n");
  EXPECT_TRUE(fails_naming([&] { read_tum_trajectory(f); }, {f + ":1:", "not finite"}));
  write_text(f, "1 0 0 0 0 0 0 0\n");
  EXPECT_TRUE(fails_naming([&] { read_tum_trajectory(f); }, {f + ":1:", "zero quaternion"}));
  write_text(f, "1 0 0 0 0 0 0 1 extra\n");
  EXPECT_TRUE(fails_naming([&] { read_tum_trajectory(f); }, {f + ":1:", "got 9"}));
  write_text(f, "# only comments\n");
  EXPECT_TRUE(fails_naming([&] { read_tum_trajectory(f); }, {f, "no poses"}));
}

TEST(TrajectoryIo, MissingAndUnwritableFilesAreNamed) {
  TempDir dir("traj");
  EXPECT_TRUE(fails_naming([&] { read_tum_trajectory(dir.str("none.txt")); }, {dir.str("none.txt"), "cannot open"}));
  const std::string out = dir.str("no/dir/t.txt");
  EXPECT_TRUE(fails_naming([&] { write_tum_trajectory(out, random_trajectory(2, 1)); }, {out, "cannot open"}));
}

}  // namespace
}  // namespace hf::io::test
