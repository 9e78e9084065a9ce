// `hlsfusion synth`: writes the synthetic sequence as a TUM RGB-D folder for other tools.
#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"
#include "io/tum_writer.hpp"
#include "source.hpp"

namespace hf::cli {

void add_synth_command(CLI::App& app, SynthOptions& o) {
  add_source_options(app, o.source, /*synthetic_only=*/true);
  app.add_option("--out", o.out, "Output folder (TUM RGB-D layout)")->required();
  app.add_option("--frames", o.frames, "Frames to write (default: all)");
}

int synth_command(const SynthOptions& o) {
  if (o.frames < 0) throw UsageError("--frames must be a positive number of frames");
  SourceOptions src = o.source;
  src.synthetic = true;
  auto data = open_source(src);
  const size_t n = frames_to_process(o.frames, o.frames != 0, data->size());
  make_directory(o.out);
  Progress progress(n, true);
  io::write_tum_folder(o.out, *data, n, [&](size_t i, size_t total) { progress.update(i + 1, "writing " + std::to_string(total) + " frames"); });
  progress.finish();
  std::printf("wrote %zu frames to %s (depth/*.png at 5000 units/m, depth.txt, groundtruth.txt, camera.txt)\n", n,
              o.out.c_str());
  return 0;
}

}  // namespace hf::cli
