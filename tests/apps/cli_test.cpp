// The CLI contract: flags, exit statuses (0 ok, 2 usage, 1 bad input), messages, output files.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string output;  // stdout + stderr
};

Result hlsfusion(const std::string& args) {
  const std::string cmd = std::string(HF_CLI_PATH) + " " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hf_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string trajectory() { return std::string(HF_SHARED_DIR) + "/data/icl_nuim_lr2.gt.freiburg"; }
  // Small and quick: 80x60 compute size, 64^3 voxels.
  static std::string small() { return " --ratio 8 --volume-resolution 64 --quiet --trajectory " + trajectory(); }
  fs::path dir_;
};

TEST_F(Cli, NoSubcommandIsAUsageError) { EXPECT_EQ(hlsfusion("").status, 2); }

TEST_F(Cli, HelpSucceeds) {
  const Result r = hlsfusion("run --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("--volume-resolution"), std::string::npos);
}

TEST_F(Cli, RunNeedsExactlyOneSource) {
  const Result r = hlsfusion("run --out " + path("o"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--synthetic"), std::string::npos) << r.output;
}

TEST_F(Cli, MissingDatasetNamesThePath) {
  const Result r = hlsfusion("run --dataset " + path("nowhere") + " --out " + path("o"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(path("nowhere")), std::string::npos) << r.output;
}

TEST_F(Cli, ImpossibleParametersAreNamed) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--ratio 3", "ratio"},
      {"--volume-resolution 0", "volume-resolution"},
      {"--mu -0.1", "mu"},
      {"--volume-size 0", "volume-size"},
      {"--tracking-rate 0", "tracking-rate"},
  };
  for (const auto& [flags, word] : cases) {
    const Result r = hlsfusion("run --synthetic --frames 2 --quiet --out " + path("o") + " " + flags +
                               " --trajectory " + trajectory());
    EXPECT_EQ(r.status, 1) << flags << ": " << r.output;
    EXPECT_NE(r.output.find(word), std::string::npos) << flags << ": " << r.output;
  }
}

TEST_F(Cli, MalformedFlagValuesAreUsageErrors) {
  for (const std::string flags : {"--camera 1,2,3", "--camera a,b,c,d", "--init-pose 0.5,x,0", "--schedule turbo",
                                  "--frames -3", "--depth-scale 0"}) {
    const Result r = hlsfusion("run --synthetic --quiet --out " + path("o") + " " + flags);
    EXPECT_EQ(r.status, 2) << flags << ": " << r.output;
  }
}

TEST_F(Cli, BadConfigFilesAreNamed) {
  const Result missing = hlsfusion("run --synthetic --quiet --out " + path("o") + " --config " + path("none.json"));
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.output.find("none.json"), std::string::npos) << missing.output;
  std::ofstream(path("bad.json")) << "{\"volume_resolution\": 128, \"no_such_key\": 1}";
  const Result unknown = hlsfusion("run --synthetic --quiet --out " + path("o") + " --config " + path("bad.json"));
  EXPECT_EQ(unknown.status, 1);
  EXPECT_NE(unknown.output.find("no_such_key"), std::string::npos) << unknown.output;
  std::ofstream(path("broken.json")) << "{\"volume_resolution\": ";
  const Result broken = hlsfusion("run --synthetic --quiet --out " + path("o") + " --config " + path("broken.json"));
  EXPECT_EQ(broken.status, 1);
  EXPECT_NE(broken.output.find("broken.json"), std::string::npos) << broken.output;
}

TEST_F(Cli, ConfigFileValuesAreUsedAndFlagsOverrideThem) {
  std::ofstream(path("c.json")) << "{\"volume_resolution\": 32, \"mu_m\": 0.2, \"tracking_rate\": 3}";
  const Result r = hlsfusion("run --synthetic --frames 3 --no-renders --out " + path("o") + small() +
                             " --config " + path("c.json") + " --mu 0.15");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(path("o/summary.json"));
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["config"]["volume_resolution"], 64);  // flag beats file
  EXPECT_EQ(j["config"]["tracking_rate"], 3);       // file beats default
  EXPECT_EQ(j["config"]["integration_rate"], 1);    // run's own default
  EXPECT_FLOAT_EQ(j["config"]["mu_m"].get<float>(), 0.15f);
}

// run tracks and integrates every frame unless told otherwise (issue 11); the flags still set
// the SLAMBench thesis configuration's rate 2.
TEST_F(Cli, RunTracksAndIntegratesEveryFrameByDefault) {
  const Result r = hlsfusion("run --synthetic --frames 6 --no-renders --out " + path("o") + small());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(path("o/summary.json"));
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["config"]["tracking_rate"], 1);
  EXPECT_EQ(j["config"]["integration_rate"], 1);
  const Result r2 = hlsfusion("run --synthetic --frames 6 --no-renders --tracking-rate 2 --integration-rate 2 --out " +
                              path("o2") + small());
  ASSERT_EQ(r2.status, 0) << r2.output;
  std::ifstream in2(path("o2/summary.json"));
  const auto j2 = nlohmann::json::parse(in2);
  EXPECT_EQ(j2["config"]["tracking_rate"], 2);
  EXPECT_EQ(j2["config"]["integration_rate"], 2);
}

TEST_F(Cli, SyntheticRunWritesEveryOutput) {
  const Result r = hlsfusion("run --synthetic --frames 8 --out " + path("o") + small());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"trajectory.tum", "groundtruth.tum", "summary.json", "mesh.ply", "render_final.png", "render_birdseye.png",
                        "trajectory_top.png"})
    EXPECT_TRUE(fs::exists(path(std::string("o/") + f))) << f;
  std::ifstream in(path("o/summary.json"));
  const auto j = nlohmann::json::parse(in);
  for (const char* k : {"frames", "tracked_frames", "integrated_frames", "fps", "kernel_ms", "schedule", "config",
                        "ate_rmse_m", "ate_mean_m", "ate_median_m", "ate_max_m", "rpe_trans_m", "rpe_rot_deg"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["frames"], 8);
  EXPECT_EQ(j["schedule"]["raycast"], "fast");  // the default
  EXPECT_TRUE(j["kernel_ms"].contains("bilateral_filter"));
  std::ifstream traj(path("o/trajectory.tum"));
  int lines = 0;
  for (std::string l; std::getline(traj, l);) lines += !l.empty() && l[0] != '#';
  EXPECT_EQ(lines, 8);
}

TEST_F(Cli, SynthThenRunOnTheTumFolderThenEval) {
  ASSERT_EQ(hlsfusion("synth --frames 6 --out " + path("tum") + " --trajectory " + trajectory()).status, 0);
  const Result r = hlsfusion("run --dataset " + path("tum") + " --out " + path("o") +
                             " --ratio 8 --volume-resolution 64 --quiet --init-pose 0.5,0.5,0.15");
  ASSERT_EQ(r.status, 0) << r.output;
  const Result e =
      hlsfusion("eval --estimate " + path("o/trajectory.tum") + " --groundtruth " + path("tum/groundtruth.txt") +
                " --json " + path("e.json"));
  ASSERT_EQ(e.status, 0) << e.output;
  std::ifstream in(path("e.json"));
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["matched"], 6);
  EXPECT_LT(j["ate_rmse_m"].get<double>(), 0.05);
}

TEST_F(Cli, EvalScoresARunsMeshAgainstTheSyntheticScene) {
  ASSERT_EQ(hlsfusion("run --synthetic --frames 6 --out " + path("o") + small()).status, 0);
  const Result e = hlsfusion("eval --estimate " + path("o/trajectory.tum") + " --groundtruth " + path("o/groundtruth.tum") +
                             " --mesh " + path("o/mesh.ply") + " --json " + path("e.json"));
  ASSERT_EQ(e.status, 0) << e.output;
  std::ifstream in(path("e.json"));
  const auto j = nlohmann::json::parse(in);
  // 12.5 cm voxels at 64^3 over 8 m: the surface is found within a few centimetres.
  EXPECT_GT(j["recon_completeness"].get<double>(), 0.05);
  EXPECT_LT(j["recon_mean_abs_m"].get<double>(), 0.06);
  std::ifstream summary(path("o/summary.json"));
  const auto s = nlohmann::json::parse(summary);
  // Same frame tie (first pose) as `run` uses: the two scores agree.
  EXPECT_NEAR(j["recon_mean_abs_m"].get<double>(), s["recon_mean_abs_m"].get<double>(), 1e-6);
}

TEST_F(Cli, EvalRejectsMalformedTrajectories) {
  std::ofstream(path("bad.txt")) << "0 1 2 3 0 0 0 1\n1 1 2 oops 0 0 0 1\n";
  const Result r = hlsfusion("eval --estimate " + path("bad.txt") + " --groundtruth " + trajectory());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("bad.txt:2"), std::string::npos) << r.output;
}

TEST_F(Cli, InitPoseAutoRuns) {
  const Result r = hlsfusion("run --synthetic --frames 4 --no-renders --init-pose auto --out " + path("o") + small());
  ASSERT_EQ(r.status, 0) << r.output;
}

// ---- the hw schedule: run --schedule hw / --hw, kernels --accuracy / --end-to-end -------------

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in, nullptr, false);
}

TEST_F(Cli, RunHwListPutsThoseKernelsInHw) {
  const Result r = hlsfusion("run --synthetic --frames 5 --no-renders --hw bilateral_filter,track --out " +
                             path("o") + small());
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json s = read_json(path("o/summary.json"));
  EXPECT_EQ(s["schedule"]["bilateral_filter"], "hw");
  EXPECT_EQ(s["schedule"]["track"], "hw");
  EXPECT_EQ(s["schedule"]["integrate"], "fast");
  EXPECT_GT(s["tracked_frames"].get<int>(), 0);
}

TEST_F(Cli, RunScheduleHwKeepsCpuKernelsOnRef) {
  const Result r = hlsfusion("run --synthetic --frames 5 --no-renders --schedule hw --out " + path("o") + small());
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json s = read_json(path("o/summary.json"));
  EXPECT_EQ(s["schedule"]["raycast"], "hw");
  EXPECT_EQ(s["schedule"]["integrate"], "hw");
  EXPECT_EQ(s["schedule"]["update_pose"], "ref");
  EXPECT_EQ(s["schedule"]["check_pose"], "ref");
  EXPECT_GT(s["tracked_frames"].get<int>(), 0);
}

TEST_F(Cli, RunHwRejectsUnknownAndCpuOnlyKernels) {
  Result r = hlsfusion("run --synthetic --frames 2 --hw nosuch --out " + path("o") + small());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("unknown kernel 'nosuch'"), std::string::npos) << r.output;
  r = hlsfusion("run --synthetic --frames 2 --hw update_pose --out " + path("o") + small());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("no hw design"), std::string::npos) << r.output;
}

TEST_F(Cli, KernelsNeedsExactlyOneMode) {
  EXPECT_EQ(hlsfusion("kernels --synthetic").status, 2);
  EXPECT_EQ(hlsfusion("kernels --accuracy --end-to-end --synthetic").status, 2);
}

TEST_F(Cli, KernelsAccuracyWritesTheContractJson) {
  const Result r = hlsfusion("kernels --accuracy --synthetic --frames 8 --samples 1 --ratio 4 --volume-resolution 64"
                             " --trajectory " + trajectory() + " --json " + path("acc.json") +
                             " --markdown " + path("acc.md"));
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = read_json(path("acc.json"));
  for (const char* k : {"mm2m_sample", "bilateral_filter", "half_sample", "depth2vertex", "vertex2normal", "track",
                        "reduce", "integrate", "raycast"}) {
    SCOPED_TRACE(k);
    ASSERT_TRUE(j.contains(k));
    for (const char* key : {"mean_rel_error_pct", "max_abs_error", "validity_mismatches", "elements",
                            "thesis_error_pct", "hw_model_ms"})
      EXPECT_TRUE(j[k].contains(key)) << key;
    EXPECT_GT(j[k]["elements"].get<double>(), 0);
  }
  EXPECT_EQ(j["mm2m_sample"]["mean_rel_error_pct"].get<double>(), 0.0);  // float design: bit-exact
  EXPECT_LE(j["bilateral_filter"]["mean_rel_error_pct"].get<double>(), 0.03);
  EXPECT_EQ(j["track"]["thesis_error_pct"].get<double>(), 1.13);
  EXPECT_TRUE(j["raycast"]["thesis_error_pct"].is_null());  // the thesis did not attempt it
  std::ifstream md(path("acc.md"));
  std::string first;
  std::getline(md, first);
  EXPECT_NE(first.find("thesis error"), std::string::npos);
}

TEST_F(Cli, KernelsEndToEndWritesTheContractJson) {
  const Result r = hlsfusion("kernels --end-to-end --synthetic --frames 8 --kernels bilateral_filter,all --ratio 4"
                             " --volume-resolution 64 --trajectory " + trajectory() + " --json " + path("e2e.json"));
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = read_json(path("e2e.json"));
  for (const char* k : {"bilateral_filter", "all"}) {
    SCOPED_TRACE(k);
    ASSERT_TRUE(j.contains(k));
    EXPECT_GT(j[k]["ate_rmse_m"].get<double>(), 0);
    EXPECT_GT(j[k]["ref_ate_rmse_m"].get<double>(), 0);
    EXPECT_GT(j[k]["tracked_frames"].get<int>(), 0);
  }
  EXPECT_FALSE(j.contains("mm2m_sample"));  // only the kernels asked for
  EXPECT_EQ(hlsfusion("kernels --end-to-end --synthetic --kernels check_pose --frames 8").status, 2);
}

// `hlsfusion fpga`: the timed SoC model's report, JSON keys, Gantt chart and --verify.
TEST_F(Cli, FpgaReportsTheModelBesideTheThesis) {
  const Result r = hlsfusion("fpga --arch hls --frames 4 --json " + path("f.json") + " --gantt " + path("g.png"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("thesis  4.13 ms"), std::string::npos) << r.output;
  std::ifstream in(path("f.json"));
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key : {"arch", "part", "initiation_interval_ms", "iteration_latency_ms", "fps", "bottleneck", "kernels"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["arch"], "hls");
  for (const auto& k : j["kernels"])
    for (const char* key : {"name", "isolated_ms", "start_ms", "end_ms"}) EXPECT_TRUE(k.contains(key)) << key;
  EXPECT_GT(fs::file_size(path("g.png")), 1000u);
}

TEST_F(Cli, FpgaWhatIfsSayWhatTheyChanged) {
  const Result r = hlsfusion("fpga --arch coexistence --frames 4 --ps-program-order --json " + path("w.json"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("what if: the PS issues in one blocking program order"), std::string::npos) << r.output;
  std::ifstream in(path("w.json"));
  EXPECT_EQ(nlohmann::json::parse(in).value("ps_program_order", false), true);
  const Result bad = hlsfusion("fpga --part-param ddr.mixed");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("NAME=VALUE"), std::string::npos) << bad.output;
}

TEST_F(Cli, FpgaVerifiesTheArchitecturesOnRealFrames) {
  const Result r = hlsfusion("fpga --arch all --frames 3 --verify --synthetic --verify-frames 1 --trajectory " +
                             trajectory() + " --json " + path("v.json"));
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(path("v.json"));
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["architectures"].size(), 5u);  // the thesis's three and the hybrid with 2 and 4 ports
  for (const auto& a : j["architectures"]) {
    EXPECT_EQ(a["verify"]["frames"], 1) << a["arch"];
    // Table 5.1 at 640x480: 4 depth maps (76800 + 76800 + 19200 + 4800) and 3 x 2 point maps of 3 floats.
    EXPECT_EQ(a["verify"]["elements"], 177600 + 3 * 2 * 100800) << a["arch"];
    EXPECT_EQ(a["verify"]["mismatches"], 0) << a["arch"];
  }
}

TEST_F(Cli, FpgaRejectsUnknownNamesAsUsageErrors) {
  EXPECT_EQ(hlsfusion("fpga --arch systolic").status, 2);
  const Result r = hlsfusion("fpga --part virtex2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("zynq7020"), std::string::npos) << r.output;
  EXPECT_EQ(hlsfusion("fpga --bilateral 7x7").status, 2);
  EXPECT_EQ(hlsfusion("fpga --arch all --gantt " + path("g.png")).status, 2);
  EXPECT_EQ(hlsfusion("fpga --synthetic").status, 2);  // frames without --verify
}

// `hlsfusion fpga --arch full` / `--select` (issue 10): the whole frame with the work a run measured.
TEST_F(Cli, FpgaFullPredictsBothPartsFromARunOfTheSequence) {
  const Result r = hlsfusion("fpga --arch full --part all --synthetic --frames 5 --trajectory " + trajectory() +
                             " --json " + path("full.json"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("bottleneck"), std::string::npos) << r.output;
  const nlohmann::json j = read_json(path("full.json"));
  EXPECT_EQ(j["frames"], 5);
  ASSERT_EQ(j["full"].size(), 2u);
  double fps[2] = {0, 0};
  for (int p = 0; p < 2; ++p) {
    const nlohmann::json& f = j["full"][p];
    for (const char* key : {"mean_frame_ms", "p90_frame_ms", "fps", "bottleneck", "kernels", "resources",
                            "front_architecture", "tracking_rate", "integration_rate", "time_by_bound"})
      EXPECT_TRUE(f.contains(key)) << key;
    fps[p] = f["fps"].get<double>();
    EXPECT_GT(fps[p], 0);
    for (const char* key : {"bram18k", "dsp", "ff", "lut", "fits"}) EXPECT_TRUE(f["resources"].contains(key)) << key;
    // Every kernel of the loop appears, each on the FPGA with its resources.
    std::set<std::string> names;
    for (const auto& k : f["kernels"]) {
      names.insert(k["kernel"].get<std::string>());
      if (k["where"] == "FPGA") {
        EXPECT_TRUE(k.contains("resources")) << k["kernel"];
      }
    }
    for (const char* k : {"track", "reduce", "update_pose", "check_pose", "integrate", "raycast"})
      EXPECT_TRUE(names.count(k)) << k;
  }
  EXPECT_GT(fps[1], fps[0]);  // the ZCU102 outruns the ZedBoard
}

TEST_F(Cli, FpgaFullRunsOnADatasetAndDrawsTheFrame) {
  ASSERT_EQ(hlsfusion("synth --frames 4 --out " + path("tum") + " --trajectory " + trajectory()).status, 0);
  const Result r = hlsfusion("fpga --arch full --dataset " + path("tum") + " --frames 4 --part zu9eg --gantt " +
                             path("full.png") + " --json " + path("d.json"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_GT(fs::file_size(path("full.png")), 1000u);
  EXPECT_EQ(read_json(path("d.json"))["full"][0]["part"], "zu9eg");
}

TEST_F(Cli, FpgaSelectGivesTheEquationsAndTheModelsOptimum) {
  const Result r = hlsfusion("fpga --select --part zynq7020 --synthetic --frames 4 --trajectory " + trajectory() +
                             " --json " + path("s.json"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("eq. 5.1"), std::string::npos) << r.output;
  const nlohmann::json s = read_json(path("s.json"))["select"][0];
  EXPECT_EQ(s["equation_5_1"]["subsets"], 512);  // exact: every subset of the nine
  EXPECT_GT(s["equation_5_1"]["fitting"].get<int>(), 0);
  EXPECT_TRUE(s["equation_5_1"]["resources"]["fits"].get<bool>());
  EXPECT_TRUE(s["model_optimum"]["resources"]["fits"].get<bool>());
  // Each optimum beats leaving everything on the PS, and the model's own choice is at least as
  // fast under the model as eq. 5.1's.
  const double all_cpu = s["all_on_cpu_ms"].get<double>();
  EXPECT_LT(s["equation_5_1"]["objective_ms"].get<double>(), all_cpu);
  EXPECT_LE(s["model_optimum"]["model_ms"].get<double>(), s["equation_5_1"]["model_ms"].get<double>() * 1.01);
}

TEST_F(Cli, FpgaFullRejectsBadOptions) {
  EXPECT_EQ(hlsfusion("fpga --select --arch block --synthetic").status, 2);
  EXPECT_EQ(hlsfusion("fpga --arch full --cpu pentium --synthetic").status, 2);
  EXPECT_EQ(hlsfusion("fpga --arch full --part virtex2 --synthetic").status, 2);
  EXPECT_EQ(hlsfusion("fpga --arch full --part all --gantt " + path("g.png") + " --synthetic").status, 2);
  EXPECT_EQ(hlsfusion("fpga --arch full --frames 0 --synthetic").status, 2);
  const Result missing = hlsfusion("fpga --arch full --dataset " + path("nowhere"));
  EXPECT_EQ(missing.status, 1) << missing.output;
  EXPECT_NE(missing.output.find("nowhere"), std::string::npos) << missing.output;
}

TEST_F(Cli, FpgaResourcesTablesBothPartsBesideTheThesis) {
  const Result r = hlsfusion("fpga --resources --part all --markdown " + path("r.md"));
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* s : {"xc7z020", "xczu9eg", "integrate", "coexistence", "estimate"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s;
  EXPECT_GT(fs::file_size(path("r.md")), 500u);
  EXPECT_EQ(hlsfusion("fpga --resources --part virtex2").status, 2);
}

}  // namespace
