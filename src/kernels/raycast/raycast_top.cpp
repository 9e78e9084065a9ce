// raycast's synthesis top: AXI interfaces and the DATAFLOW of ray generation -> march -> write.
// The m_axi depths are the maxima of src/hw/hw_limits.hpp (the cosim testbench uses 64^3, 64x48).
#include "kernels/raycast/raycast_top.hpp"

namespace hf {
namespace hw {

void raycast_top(const VoxelWord* volume, const unsigned* empty_bricks, float* vertex, float* normal,
                 RaycastArgs args, unsigned* steps, unsigned* fetches) {
  // clang-format off
#pragma HLS INTERFACE m_axi port=volume offset=slave bundle=gmem0 depth=kHwDepthVolume max_read_burst_length=16 num_read_outstanding=16
#pragma HLS INTERFACE m_axi port=empty_bricks offset=slave bundle=gmem1 depth=kHwDepthEmptyBricks
#pragma HLS INTERFACE m_axi port=vertex offset=slave bundle=gmem2 depth=kHwDepthMap3
#pragma HLS INTERFACE m_axi port=normal offset=slave bundle=gmem3 depth=kHwDepthMap3
#pragma HLS INTERFACE s_axilite port=args
#pragma HLS INTERFACE s_axilite port=steps
#pragma HLS INTERFACE s_axilite port=fetches
#pragma HLS INTERFACE s_axilite port=return
#pragma HLS DATAFLOW
  // clang-format on
  hls::stream<RayJob> rays("raycast_rays");
  hls::stream<RayHit> hits("raycast_hits");
  // clang-format off
#pragma HLS STREAM variable=rays depth=16
#pragma HLS STREAM variable=hits depth=16
  // clang-format on
  raycast_rays<kRaycastMaxRows, kRaycastMaxCols>(args, rays);
  raycast_march<kRaycastMaxRows, kRaycastMaxCols, kRaycastMaxRes>(volume, empty_bricks, args, rays, hits, steps,
                                                                  fetches);
  raycast_write<kRaycastMaxRows, kRaycastMaxCols>(hits, vertex, normal, args);
}

}  // namespace hw
}  // namespace hf
