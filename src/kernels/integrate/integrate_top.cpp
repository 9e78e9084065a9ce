// Synthesis top of integrate: stream the depth map into the kernel stage, which keeps it on chip
// and updates the DRAM volume in place (DATAFLOW; the volume is a read-modify-write m_axi port).
#include "kernels/integrate/integrate_top.hpp"

#include "hw/stream_image.hpp"

namespace hf {
namespace hw {

void integrate_top(const float* depth, VoxelWord* vol, IntegrateHwParams p, unsigned* visited) {
  // clang-format off
#pragma HLS INTERFACE m_axi port=depth offset=slave bundle=gmem0 depth=kHwDepthImage
#pragma HLS INTERFACE m_axi port=vol offset=slave bundle=gmem1 depth=kHwDepthVolume
#pragma HLS INTERFACE s_axilite port=p
#pragma HLS INTERFACE s_axilite port=visited
#pragma HLS INTERFACE s_axilite port=return
#pragma HLS DATAFLOW
  // clang-format on
  hls::stream<float> pixels;
  read_image<kIntegrateMaxRows, kIntegrateMaxCols>(depth, pixels, p.rows, p.cols);
  integrate_kernel<kIntegrateMaxRows, kIntegrateMaxCols, kIntegrateMaxResolution>(pixels, vol, p, *visited);
}

}  // namespace hw
}  // namespace hf
