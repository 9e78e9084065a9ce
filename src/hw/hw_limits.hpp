#pragma once
// The synthesis target's maximum sizes, in one place: every design's compile-time ROWS / COLS,
// the tops' m_axi depth= pragmas and the drivers' size checks derive from these. The part, the
// clock and the Vitis steps live beside them in hls/settings.tcl.
//
// The defaults fit an xc7z020 (the thesis's Zynq-7020): 320x240 compute-size frames (a 640x480
// Kinect frame at ratio 2), the 41-row track scratchpad, 256^3 volumes. Synthesis
// (hls/*/run_hls.tcl) uses them as they are. The CMake C-simulation build (hf_hw_csim) defines
// HF_HW_MAX_ROWS=480, HF_HW_MAX_COLS=640 and HF_HW_MAX_VOLUME_RES=512, so that the hw schedule
// also runs `--ratio 1` and 512^3 volumes on the host; those maxima exceed the Zynq-7020's
// BRAM (integrate's on-chip depth block, the empty-brick map) and are not meant for synthesis.
// Override any of them with -D to size the designs for another part.
//
// Every value is a single identifier, usable in a pragma (Vitis accepts constexpr names and
// #define'd values in depth=, UG1399 "Using Constants with Pragmas").

#ifndef HF_HW_MAX_ROWS
#define HF_HW_MAX_ROWS 240  ///< compute-size frame height (px)
#endif
#ifndef HF_HW_MAX_COLS
#define HF_HW_MAX_COLS 320  ///< compute-size frame width (px)
#endif
#ifndef HF_HW_MAX_SENSOR_ROWS
#define HF_HW_MAX_SENSOR_ROWS 480  ///< sensor frame (mm2m_sample's input): Kinect 640x480
#endif
#ifndef HF_HW_MAX_SENSOR_COLS
#define HF_HW_MAX_SENSOR_COLS 640
#endif
#ifndef HF_HW_MAX_VOLUME_RES
#define HF_HW_MAX_VOLUME_RES 256  ///< voxels per volume side (integrate, raycast)
#endif
#ifndef HF_HW_TRACK_DY
#define HF_HW_TRACK_DY 20  ///< track's scratchpad: 2 dy + 1 model rows (the thesis's 41)
#endif

namespace hf {
namespace hw {

// ---- the maxima ---------------------------------------------------------------------------
constexpr int kHwMaxRows = HF_HW_MAX_ROWS;
constexpr int kHwMaxCols = HF_HW_MAX_COLS;
constexpr int kHwMaxSensorRows = HF_HW_MAX_SENSOR_ROWS;
constexpr int kHwMaxSensorCols = HF_HW_MAX_SENSOR_COLS;
constexpr int kHwMaxVolumeRes = HF_HW_MAX_VOLUME_RES;
constexpr int kHwTrackDy = HF_HW_TRACK_DY;

static_assert(kHwMaxCols % 8 == 0 && kHwMaxSensorCols % 8 == 0, "rows are packed 8 pixels to a 128-bit word");
static_assert(kHwMaxVolumeRes % 8 == 0, "raycast's bricks are 8 cells a side");

// ---- derived: the m_axi depths (elements of the port's type) ------------------------------
constexpr int kHwMaxPixels = kHwMaxRows * kHwMaxCols;                     ///< one compute-size image
constexpr int kHwMaxSensorPixels = kHwMaxSensorRows * kHwMaxSensorCols;   ///< one sensor frame
constexpr int kHwDepthImage = kHwMaxPixels;                               ///< float / 128-bit point per pixel
constexpr int kHwDepthSensorWords = kHwMaxSensorPixels / 8;               ///< mm2m in: 8 x u16 per word
constexpr int kHwDepthMm2mOutWords = kHwMaxSensorPixels / 4;              ///< mm2m out at ratio 1: 4 floats per word
constexpr int kHwDepthHalfSampleIn = kHwMaxPixels / 4;                    ///< half_sample in: 4 floats per word
constexpr int kHwDepthHalfSampleOut = kHwMaxPixels / 8;                   ///< half_sample out: 2 floats per word, half the rows
constexpr int kHwDepthMap3 = 3 * kHwMaxPixels;                            ///< raycast maps: 3 floats per pixel
constexpr int kHwDepthVolume = kHwMaxVolumeRes * kHwMaxVolumeRes * kHwMaxVolumeRes;  ///< voxels
constexpr int kHwDepthEmptyBricks = kHwDepthVolume / (8 * 8 * 8) / 32;    ///< raycast's bitmap words
constexpr int kHwDepthSums = 32;                                          ///< reduce's accumulators

}  // namespace hw
}  // namespace hf
