// Cost model of raycast's hw design (hw_cost_model.hpp); trip counts are raycast_hw.hpp's loops.
// The march runs one iteration per cycle (II=1): one sample of one of the 64 interleaved rays
// (up to 5 samples of an empty brick), a ray start, or a turn lost waiting for a brick. The brick
// refill engine runs beside it (hit under miss): ~32 cycles of AXI latency, then one voxel per
// cycle, 729 voxels = 81 bursts of 9 x 4 bytes; its time is inside the iteration count (a frame
// takes at least refills x 761 cycles). Ray generation (II=4) and the write stage (II=3) run
// beside the march (DATAFLOW) and are shorter, so they add only their pipeline depth. The thesis
// has no raycast design (thesis_ms = -1).
#include <sstream>

#include "eval/hw_cost_model.hpp"

namespace hf::eval {

namespace {

// Measured by the C-simulation on the synthetic lr2 room (tests/hw/raycast_hw_test.cpp, 320x240,
// 256^3 over 8 m, noisy, poses of frames 0 and 24): march iterations per pixel and brick refills
// per frame, used when the caller has no counts.
constexpr double kTypicalStepsPerPixel = 35.5;
constexpr double kTypicalFetchesPerPixel = 1710.0 / (320.0 * 240.0);
constexpr double kBrickVoxels = 729;     // 9^3: 8^3 cells and a one-voxel apron
constexpr double kBrickBurstBytes = 36;  // one brick row: 9 voxels x 4 bytes, 81 per brick
constexpr double kPipelineDepth = 100;   // march chain (~60) plus the ray and write stages' fill

}  // namespace

HwCostEstimate hw_cost_raycast(const HwCostInputs& in) {
  const double px = double(in.input_width / in.ratio) * (in.input_height / in.ratio);
  const bool measured_steps = in.raycast_steps_per_frame > 0, measured_fetches = in.raycast_brick_fetches_per_frame > 0;
  const double steps = measured_steps ? in.raycast_steps_per_frame : kTypicalStepsPerPixel * px;
  const double fetches = measured_fetches ? in.raycast_brick_fetches_per_frame : kTypicalFetchesPerPixel * px;
  const int nb = (in.volume_resolution + 7) / 8;
  const double bitmap_words = double((static_cast<long long>(nb) * nb * nb + 31) / 32);
  const double cycles = bitmap_words + steps + kPipelineDepth;
  std::ostringstream f;
  f << bitmap_words << " empty-brick bitmap words + " << steps << " march iterations at II=1 ("
    << (measured_steps ? "C-sim count" : "typical 35.5 per pixel") << ", refills overlapped) + " << kPipelineDepth
    << " fill; DRAM: " << fetches << " brick refills (" << (measured_fetches ? "C-sim count" : "typical") << ") x "
    << kBrickVoxels << " voxels = " << fetches * kBrickVoxels * 4 / 1e6 << " MB (" << fetches * 81 << " bursts of "
    << kBrickBurstBytes << " B) + " << px * 24 / 1e6 << " MB of vertex/normal maps";
  // in: one voxel per refill beat; out: vertex + normal, 3 floats each; the thesis has no raycast
  return make_hw_cost_estimate("raycast", cycles, 4, 24, -1, f.str());
}

}  // namespace hf::eval
