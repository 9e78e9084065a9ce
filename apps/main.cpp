// hlsfusion: the command-line entry point. Exit status 0 success, 2 usage error, 1 bad input or
// runtime failure.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>

#include "cli_common.hpp"
#include "commands.hpp"
#include "hlsfusion/types.hpp"

namespace {

/// With libgomp's defaults the idle OpenMP thread can end up sharing the main thread's CPU after a
/// stretch of serial work, and every parallel region then waits a scheduler slice (~8 ms measured
/// on the 2-core machines here, for kernels of 1 ms). Binding threads to cores avoids it, but
/// libgomp reads OMP_PROC_BIND when it loads, before main: so set it and re-execute once. A user's
/// own OMP_PROC_BIND is respected.
void bind_openmp_threads(char** argv) {
  if (std::getenv("OMP_PROC_BIND") != nullptr) return;
  setenv("OMP_PROC_BIND", "true", 1);
  execv("/proc/self/exe", argv);  // returns only on failure: then run unbound
}

}  // namespace

int main(int argc, char** argv) {
  bind_openmp_threads(argv);
  using namespace hf::cli;
  CLI::App app{"hlsfusion: KinectFusion dense SLAM with ref / fast / HLS kernel schedules"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help for every subcommand");

  RunOptions run;
  CLI::App* run_cmd = app.add_subcommand("run", "Run KinectFusion over a dataset and write trajectory, summary, mesh, pictures");
  add_run_command(*run_cmd, run);
  EvalOptions ev;
  CLI::App* eval_cmd = app.add_subcommand("eval", "ATE and RPE of an estimated trajectory against ground truth");
  add_eval_command(*eval_cmd, ev);
  MapOptions mesh_opts, render_opts;
  CLI::App* mesh_cmd = app.add_subcommand("mesh", "Marching-cubes mesh (PLY) of a saved map (run --save-volume)");
  add_mesh_command(*mesh_cmd, mesh_opts);
  CLI::App* render_cmd = app.add_subcommand("render", "Shaded picture (PNG) of a saved map, from its pose or from above");
  add_render_command(*render_cmd, render_opts);
  SynthOptions syn;
  CLI::App* synth_cmd = app.add_subcommand("synth", "Write the synthetic sequence as a TUM RGB-D folder");
  add_synth_command(*synth_cmd, syn);

  BenchOptions bench;
  CLI::App* bench_cmd = app.add_subcommand("bench", "Time schedules (default ref vs fast) on the same frames in one process");
  add_bench_command(*bench_cmd, bench);
  TableOptions tab;
  CLI::App* table_cmd = app.add_subcommand("table", "Markdown table of several runs' summary.json (for README / docs)");
  add_table_command(*table_cmd, tab);

  KernelsOptions kern;
  CLI::App* kernels_cmd =
      app.add_subcommand("kernels", "hw (HLS C-simulation) kernels against ref: --accuracy per kernel, --end-to-end in the SLAM loop");
  add_kernels_command(*kernels_cmd, kern);

  FpgaOptions fpga;
  CLI::App* fpga_cmd = app.add_subcommand(
      "fpga", "The FPGA system on a timed SoC model: the chapter-5 architectures (II, latency, FPS; --verify: "
             "C-simulated), the whole frame (--arch full), the offload choice (--select), resources (--resources)");
  add_fpga_command(*fpga_cmd, fpga);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "hlsfusion: %s\nRun 'hlsfusion --help' for usage.\n", e.what());
    return 2;
  }
  try {
    if (*run_cmd) return run_command(run, *run_cmd);
    if (*eval_cmd) return eval_command(ev);
    if (*mesh_cmd) return mesh_command(mesh_opts);
    if (*render_cmd) return render_command(render_opts);
    if (*synth_cmd) return synth_command(syn);
    if (*table_cmd) return table_command(tab);
    if (*bench_cmd) return bench_command(bench);
    if (*kernels_cmd) return kernels_command(kern, *kernels_cmd);
    if (*fpga_cmd) return fpga_command(fpga, *fpga_cmd);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "hlsfusion: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {  // unknown schedule / kernel names
    std::fprintf(stderr, "hlsfusion: %s\n", e.what());
    return 2;
  } catch (const hf::InputError& e) {
    std::fprintf(stderr, "hlsfusion: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hlsfusion: error: %s\n", e.what());
    return 1;
  }
  return 2;
}
