#pragma once
// The CLI's subcommands: each registers its flags on a CLI11 app and runs after parsing.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "hlsfusion/config.hpp"
#include "io/dataset.hpp"

namespace hf::cli {

struct SourceOptions {
  bool synthetic = false;
  std::string dataset;
  std::string camera;       ///< "fx,fy,cx,cy"
  float depth_scale = -1;   ///< units per metre; -1 = the dataset's own
  bool no_noise = false;
  uint64_t seed = 42;
  std::string trajectory;   ///< synthetic camera path
  std::string scene = "living_room";  ///< synthetic room layout
  std::string path;         ///< synthetic generated camera path family (empty: --trajectory)
  long long path_frames = 300;
};
void add_source_options(CLI::App& app, SourceOptions& o, bool synthetic_only = false);

struct RunOptions {
  SourceOptions source;
  long long frames = 0;  ///< 0: all
  std::string out = "hlsfusion_out";
  int ratio = 0, volume_resolution = 0, tracking_rate = 0, integration_rate = 0;
  float volume_size = 0, mu = 0;
  std::string init_pose, schedule = "fast", config_file;
  std::string hw;  ///< kernels to run in hw on top of `schedule` ("bilateral_filter,track")
  bool quiet = false;
  bool no_renders = false;
  std::string save_volume;  ///< saved map written at the end (and on interrupt)
  std::string load_volume;  ///< saved map to continue from
  long long start_frame = 0;  ///< first dataset frame processed
};
void add_run_command(CLI::App& app, RunOptions& o);
int run_command(const RunOptions& o, const CLI::App& sub);

/// `mesh` and `render`: what a saved map (run --save-volume) shows.
struct MapOptions {
  std::string volume, out;
  std::string view = "camera";  ///< render: "camera" (from the saved pose) or "top" (floor plan)
  std::string camera;           ///< render: fx,fy,cx,cy (default 525,525,319.5,239.5 at 640x480)
  int width = 640, height = 480;
  float mu = 0.1f;              ///< metres, the raycast's step scale
};
void add_mesh_command(CLI::App& app, MapOptions& o);
int mesh_command(const MapOptions& o);
void add_render_command(CLI::App& app, MapOptions& o);
int render_command(const MapOptions& o);

struct EvalOptions {
  std::string estimate, groundtruth, json;
  double max_dt = 0.02;
  std::string mesh;          ///< PLY to score against the synthetic scene
  std::string scene = "living_room";  ///< its layout
};
void add_eval_command(CLI::App& app, EvalOptions& o);
int eval_command(const EvalOptions& o);

struct SynthOptions {
  SourceOptions source;
  std::string out;
  long long frames = 0;  ///< 0: all
};
void add_synth_command(CLI::App& app, SynthOptions& o);
int synth_command(const SynthOptions& o);

struct BenchOptions {
  SourceOptions source;
  long long frames = 60;
  int ratio = 2, volume_resolution = 256, tracking_rate = 1, integration_rate = 1;
  float volume_size = 0;  ///< metres; 0: the default (8 m)
  std::string init_pose;  ///< fractions "x,y,z" or "auto"; empty: the dataset's suggestion
  std::string schedules = "ref,fast";
  std::string json;
};
void add_bench_command(CLI::App& app, BenchOptions& o);
int bench_command(const BenchOptions& o);

struct TableOptions {
  std::vector<std::string> runs;
  bool kernels = false;
};
void add_table_command(CLI::App& app, TableOptions& o);
int table_command(const TableOptions& o);

struct KernelsOptions {
  SourceOptions source;
  bool accuracy = false, end_to_end = false;
  long long frames = 0;      ///< pipeline frames (accuracy default 120, end-to-end default 200)
  int samples = 4;           ///< accuracy: frames compared kernel by kernel
  int ratio = 0, volume_resolution = 0, tracking_rate = 0, integration_rate = 0;  ///< 0: defaults
  std::string kernels;       ///< end-to-end: comma-separated subset (default: all nine and `all`)
  std::string json, markdown;
};
void add_kernels_command(CLI::App& app, KernelsOptions& o);
/// The configuration both `kernels` modes run: defaults, the dataset's size and camera, the flags.
Config kernels_config(const KernelsOptions& o, const io::DatasetInfo& info);
int kernels_command(const KernelsOptions& o, const CLI::App& sub);

struct FpgaOptions {
  SourceOptions source;    ///< --verify: the frames the architectures are C-simulated on
  std::string arch = "all";  ///< coexistence, block, hls, hybrid, or all
  std::string part = "zynq7020";
  double clock_mhz = 0;    ///< 0: the part's
  std::string bilateral = "3x3";
  int hybrid_ports = 2;
  int frames = 10;         ///< frames simulated back to back by the timed model
  int verify_frames = 3;   ///< --verify: frames C-simulated
  int ratio = 2;
  bool verify = false;
  std::string json, gantt, markdown;
  std::vector<std::string> part_parameters;  ///< "NAME=VALUE": what-if changes to the part
  bool ps_program_order = false;             ///< what if the PS issued calls in one blocking program order
  bool select = false;     ///< the offload choice (eq. 5.1 and the model's optimum)
  bool resources = false;  ///< print the resource estimates per kernel and architecture, beside the thesis
  int volume_resolution = 0, tracking_rate = 0, integration_rate = 0;  ///< --arch full / --select: 0 = run's defaults
  std::string cpu = "a9";  ///< --arch full / --select: how kernels on the CPU are timed
};
void add_fpga_command(CLI::App& app, FpgaOptions& o);
int fpga_command(const FpgaOptions& o, const CLI::App& sub);

}  // namespace hf::cli
