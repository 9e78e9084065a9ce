// What a run guarantees when it is interrupted, killed, fed garbage frames or asked to continue
// from a saved map; and that README's hw run writes all of its outputs.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <thread>

#include "eval/trajectory_error.hpp"
#include "io/png.hpp"
#include "io/trajectory_io.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::string trajectory() { return std::string(HF_SHARED_DIR) + "/data/icl_nuim_lr2.gt.freiburg"; }

/// Starts `hlsfusion ARGS` (exec'd by the shell, so signals reach it), output into `log`.
pid_t spawn(const std::string& args, const std::string& log) {
  const std::string cmd = "exec " + std::string(HF_CLI_PATH) + " " + args + " > " + log + " 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

/// waitpid with a deadline; returns the raw status, or -1 (and kills the child) after it.
int wait_for(pid_t pid, std::chrono::seconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  int st = 0;
  while (std::chrono::steady_clock::now() < end) {
    if (waitpid(pid, &st, WNOHANG) == pid) return st;
    std::this_thread::sleep_for(20ms);
  }
  kill(pid, SIGKILL);
  waitpid(pid, &st, 0);
  return -1;
}

int pose_lines(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string l; std::getline(in, l);) n += !l.empty() && l[0] != '#';
  return n;
}

bool wait_lines(const std::string& path, int n, std::chrono::seconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (pose_lines(path) >= n) return true;
    std::this_thread::sleep_for(20ms);
  }
  return false;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json summary(const std::string& dir) {
  std::ifstream in(dir + "/summary.json");
  return nlohmann::json::parse(in);
}

int run_cli(const std::string& args, std::string* output = nullptr) {
  const std::string log = (fs::temp_directory_path() / ("hf_rel_" + std::to_string(getpid()) + ".log")).string();
  const int st = wait_for(spawn(args, log), 600s);
  if (output) *output = slurp(log);
  fs::remove(log);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

class Reliability : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hf_rel_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  /// Final names only: a `.name.partial` file is a write that did not finish.
  std::vector<std::string> partial_files(const std::string& dir) const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename().string().find(".partial") != std::string::npos) out.push_back(e.path().string());
    return out;
  }
  fs::path dir_;
};

class Interrupt : public Reliability, public ::testing::WithParamInterface<int> {};

// SIGINT / SIGTERM: the current frame finishes, every output is written for the frames so far,
// summary.json says "interrupted", exit 128 + signal.
TEST_P(Interrupt, WritesEveryOutputForTheFramesProcessed) {
  const int sig = GetParam();
  const std::string out = path("o");
  const pid_t pid = spawn("run --synthetic --quiet --ratio 8 --volume-resolution 64 --trajectory " + trajectory() +
                              " --out " + out + " --save-volume " + path("map.vol"),
                          path("log"));
  // Six poses: past the bootstrap (tracking from frame 4), and short under the sanitizers, where
  // the CLI renders a synthetic frame in ~3 s.
  ASSERT_TRUE(wait_lines(out + "/trajectory.tum", 6, 120s)) << slurp(path("log"));
  kill(pid, sig);
  const int st = wait_for(pid, 120s);
  ASSERT_TRUE(WIFEXITED(st)) << "status " << st << "\n" << slurp(path("log"));
  EXPECT_EQ(WEXITSTATUS(st), 128 + sig) << slurp(path("log"));
  for (const char* f : {"trajectory.tum", "groundtruth.tum", "summary.json", "mesh.ply", "render_final.png",
                        "render_birdseye.png", "trajectory_top.png"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  EXPECT_TRUE(fs::exists(path("map.vol")));
  EXPECT_TRUE(partial_files(out).empty());
  const auto j = summary(out);
  EXPECT_EQ(j["interrupted"], true);
  EXPECT_EQ(j["interrupt_signal"], sig);
  const int frames = j["frames"].get<int>();
  EXPECT_GE(frames, 6);
  EXPECT_LT(frames, 880);
  EXPECT_EQ(pose_lines(out + "/trajectory.tum"), frames);
  EXPECT_EQ(j["ate_matched_poses"].get<int>(), frames);
}
INSTANTIATE_TEST_SUITE_P(Signals, Interrupt, ::testing::Values(SIGINT, SIGTERM));

// A second signal exits at once, while the outputs are being written; summary.json (written
// last) is never left half-written under its name.
TEST_F(Reliability, ASecondSignalExitsAtOnce) {
  const std::string out = path("o");
  const pid_t pid = spawn("run --synthetic --quiet --ratio 8 --volume-resolution 256 --trajectory " + trajectory() +
                              " --out " + out,
                          path("log"));
  ASSERT_TRUE(wait_lines(out + "/trajectory.tum", 6, 120s)) << slurp(path("log"));
  kill(pid, SIGINT);
  std::this_thread::sleep_for(30ms);
  kill(pid, SIGINT);
  const int st = wait_for(pid, 20s);
  ASSERT_TRUE(WIFEXITED(st)) << "status " << st;
  EXPECT_EQ(WEXITSTATUS(st), 130);
  EXPECT_FALSE(fs::exists(out + "/summary.json")) << "the second signal waited for the outputs";
  EXPECT_NO_THROW(hf::io::read_tum_trajectory(out + "/trajectory.tum"));
}

// kill -9 leaves trajectory.tum complete up to the last processed frame, and no other output
// under a final name.
TEST_F(Reliability, KillNineLeavesACompleteTrajectory) {
  const std::string out = path("o");
  const pid_t pid = spawn("run --synthetic --quiet --ratio 8 --volume-resolution 64 --trajectory " + trajectory() +
                              " --out " + out,
                          path("log"));
  ASSERT_TRUE(wait_lines(out + "/trajectory.tum", 10, 120s)) << slurp(path("log"));
  kill(pid, SIGKILL);
  const int st = wait_for(pid, 20s);
  EXPECT_TRUE(WIFSIGNALED(st));
  const hf::Trajectory t = hf::io::read_tum_trajectory(out + "/trajectory.tum");  // every line whole
  EXPECT_GE(t.size(), 10u);
  for (const auto& p : t) EXPECT_TRUE(p.pose.allFinite());
  for (const char* f : {"summary.json", "mesh.ply", "render_final.png", "render_birdseye.png", "trajectory_top.png"})
    EXPECT_FALSE(fs::exists(out + "/" + f)) << f;
}

// README's first hw command, on a few frames: every output written, exit 0 (the 800x800 floor
// plan is rendered outside the hw design's 640x480 maximum).
TEST_F(Reliability, HwRunWritesAllItsOutputs) {
  std::string log;
  const int rc = run_cli("run --synthetic --schedule hw --frames 5 --quiet --trajectory " + trajectory() + " --out " +
                             path("hw"),
                         &log);
  ASSERT_EQ(rc, 0) << log;
  for (const char* f : {"trajectory.tum", "summary.json", "mesh.ply", "render_final.png", "render_birdseye.png",
                        "trajectory_top.png"})
    EXPECT_TRUE(fs::exists(path("hw/") + f)) << f;
}

// An unsupported configuration is refused before the first frame, naming the parameter; a
// runtime/bad-input error is exit 1, not the usage status 2.
TEST_F(Reliability, UnsupportedConfigurationFailsAtStart) {
  std::ofstream(path("c.json")) << R"({"bilateral_radius": 3})";
  std::string log;
  const int rc = run_cli("run --synthetic --schedule hw --frames 5 --quiet --trajectory " + trajectory() +
                             " --config " + path("c.json") + " --out " + path("o"),
                         &log);
  EXPECT_EQ(rc, 1) << log;
  EXPECT_NE(log.find("bilateral_radius 3"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(path("o/trajectory.tum"))) << "frames were processed before the check";
}

TEST_F(Reliability, CameraOutsideTheVolumeIsWarnedAtStart) {
  std::string log;
  ASSERT_EQ(run_cli("run --synthetic --frames 2 --quiet --ratio 8 --volume-resolution 64 --init-pose 5,5,5 "
                    "--trajectory " + trajectory() + " --out " + path("o"),
                    &log),
            0)
      << log;
  EXPECT_NE(log.find("outside the volume"), std::string::npos) << log;
  ASSERT_EQ(run_cli("run --synthetic --frames 2 --quiet --ratio 8 --volume-resolution 64 --trajectory " + trajectory() +
                        " --out " + path("o2"),
                    &log),
            0);
  EXPECT_EQ(log.find("outside the volume"), std::string::npos) << log;
}

/// The depth PNGs of a TUM folder, in depth.txt's order.
std::vector<std::string> depth_files(const std::string& dir) {
  std::ifstream in(dir + "/depth.txt");
  std::vector<std::string> files;
  for (std::string l; std::getline(in, l);) {
    if (l.empty() || l[0] == '#') continue;
    std::istringstream ss(l);
    std::string ts, f;
    ss >> ts >> f;
    files.push_back(dir + "/" + f);
  }
  return files;
}

// Garbage between good frames: zeros, the maximum value and random values are processed and
// tracked as lost; a frame of another size and an undecodable PNG are skipped with a warning.
// Never a crash or a non-finite pose, and tracking comes back with the good frames.
TEST_F(Reliability, GarbageFramesInASequence) {
  const std::string tum = path("tum");
  ASSERT_EQ(run_cli("synth --frames 36 --out " + tum + " --trajectory " + trajectory()), 0);
  const std::vector<std::string> files = depth_files(tum);
  ASSERT_EQ(files.size(), 36u);
  hf::Image<uint16_t> img = hf::io::read_png_u16(files[20]);
  std::fill(img.data.begin(), img.data.end(), 0);
  hf::io::write_png_u16(files[20], img);
  std::fill(img.data.begin(), img.data.end(), 65535);
  hf::io::write_png_u16(files[21], img);
  std::mt19937 rng(3);
  for (uint16_t& d : img.data) d = static_cast<uint16_t>(rng());
  hf::io::write_png_u16(files[22], img);
  hf::io::write_png_u16(files[23], hf::Image<uint16_t>(320, 240, 5000));
  std::string png = slurp(files[24]);
  png.resize(png.size() / 2);  // a file cut short mid-write
  std::ofstream(files[24], std::ios::binary | std::ios::trunc) << png;

  std::string log;
  const int rc = run_cli("run --dataset " + tum + " --out " + path("o") +
                             " --ratio 4 --volume-resolution 128 --tracking-rate 1 --integration-rate 1 --quiet "
                             "--init-pose 0.5,0.5,0.15",
                         &log);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("skipping frame 23"), std::string::npos) << log;
  EXPECT_NE(log.find("skipping frame 24"), std::string::npos) << log;
  const auto j = summary(path("o"));
  EXPECT_EQ(j["skipped_frame_indices"], nlohmann::json::array({23, 24}));
  EXPECT_EQ(j["frames"], 34);
  const auto lost = j["lost_frame_indices"].get<std::vector<int>>();
  for (int f : {20, 21, 22}) EXPECT_NE(std::find(lost.begin(), lost.end(), f), lost.end()) << "frame " << f;
  for (int f : lost) EXPECT_TRUE(f < 4 || (f >= 20 && f <= 22)) << "good frame " << f << " lost";
  EXPECT_EQ(j["lost_frames"].get<int>(), static_cast<int>(lost.size()) + 2);
  const hf::Trajectory t = hf::io::read_tum_trajectory(path("o/trajectory.tum"));
  EXPECT_EQ(t.size(), 34u);
  for (const auto& p : t) EXPECT_TRUE(p.pose.allFinite());
}

// --save-volume, then --load-volume continues the same sequence from the saved pose; `mesh` and
// `render` read the saved map; damaged map files are named errors.
TEST_F(Reliability, SavedMapsContinueAndRender) {
  const std::string flags = " --synthetic --quiet --ratio 4 --volume-resolution 128 --trajectory " + trajectory();
  std::string log;
  ASSERT_EQ(run_cli("run" + flags + " --frames 20 --out " + path("a") + " --save-volume " + path("map.vol"), &log), 0)
      << log;
  ASSERT_EQ(run_cli("run" + flags + " --start-frame 20 --frames 20 --out " + path("b") + " --load-volume " +
                        path("map.vol"),
                    &log),
            0)
      << log;
  const auto jb = summary(path("b"));
  EXPECT_EQ(jb["start_frame"], 20);
  EXPECT_EQ(jb["lost_frames"], 0) << "the continued run lost tracking";
  EXPECT_EQ(jb["tracked_frames"], 20);  // every frame (rate 1, run's default), all of them
  // One trajectory across both runs: the second continues where the first stopped.
  hf::Trajectory both = hf::io::read_tum_trajectory(path("a/trajectory.tum"));
  const hf::Trajectory b = hf::io::read_tum_trajectory(path("b/trajectory.tum"));
  both.insert(both.end(), b.begin(), b.end());
  const hf::Trajectory gt = hf::io::read_tum_trajectory(path("a/groundtruth.tum"));
  EXPECT_LT(hf::eval::ate(both, gt).rmse_m, 0.02);

  ASSERT_EQ(run_cli("mesh --volume " + path("map.vol") + " --out " + path("m.ply"), &log), 0) << log;
  EXPECT_GT(fs::file_size(path("m.ply")), 10000u);
  ASSERT_EQ(run_cli("render --volume " + path("map.vol") + " --out " + path("r.png"), &log), 0) << log;
  ASSERT_EQ(run_cli("render --view top --width 300 --volume " + path("map.vol") + " --out " + path("t.png"), &log), 0)
      << log;
  EXPECT_TRUE(fs::exists(path("t.png")));

  std::string bytes = slurp(path("map.vol"));
  std::ofstream(path("cut.vol"), std::ios::binary) << bytes.substr(0, bytes.size() - 100);
  EXPECT_EQ(run_cli("mesh --volume " + path("cut.vol") + " --out " + path("x.ply"), &log), 1);
  EXPECT_NE(log.find("truncated"), std::string::npos) << log;
  bytes[5000] ^= 1;
  std::ofstream(path("bad.vol"), std::ios::binary) << bytes;
  EXPECT_EQ(run_cli("run" + flags + " --frames 2 --out " + path("c") + " --load-volume " + path("bad.vol"), &log), 1);
  EXPECT_NE(log.find("corrupted"), std::string::npos) << log;
  EXPECT_EQ(run_cli("run --synthetic --quiet --ratio 4 --volume-resolution 64 --trajectory " + trajectory() +
                        " --frames 2 --out " + path("d") + " --load-volume " + path("map.vol"),
                    &log),
            1);
  EXPECT_NE(log.find("128^3"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(path("x.ply")));
}

}  // namespace
