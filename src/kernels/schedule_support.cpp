// The pipeline's configuration against each kernel's schedule (hlsfusion/schedule_support.hpp).
// The hw limits are the designs' own constants (the tops' maxima from src/hw/hw_limits.hpp,
// raycast_hw.hpp) and the checks their drivers make per call, so a configuration accepted here is
// one no driver rejects.
#include "hlsfusion/schedule_support.hpp"

#include <algorithm>
#include <cmath>

#include "kernels/bilateral_filter/bilateral_filter_top.hpp"
#include "kernels/depth2vertex/depth2vertex_top.hpp"
#include "kernels/half_sample/half_sample_top.hpp"
#include "kernels/integrate/integrate_top.hpp"
#include "kernels/mm2m_sample/mm2m_sample_top.hpp"
#include "kernels/reduce/reduce_top.hpp"
#include "kernels/track/track_top.hpp"
#include "kernels/vertex2normal/vertex2normal_top.hpp"
#include "kernels/raycast/raycast_hw.hpp"

namespace hf {

namespace {

struct Problems {
  std::vector<std::string> lines;
  std::string prefix;
  void fit(const char* what, int value, int max) {
    if (value > max)
      lines.push_back(prefix + what + " " + std::to_string(value) + " exceeds the design's maximum " +
                      std::to_string(max));
  }
  void fit_size(const char* what, int w, int h, int max_w, int max_h) {
    if (w > max_w || h > max_h)
      lines.push_back(prefix + what + " " + std::to_string(w) + "x" + std::to_string(h) +
                      " exceeds the design's maximum " + std::to_string(max_w) + "x" + std::to_string(max_h));
  }
  void add(const std::string& s) { lines.push_back(prefix + s); }
};

/// hw depth2vertex's ray_t holds (x - cx) / fx within +-8 and needs fx, fy above 1 px (its driver).
void depth2vertex_hw(Problems& p, const Config& c) {
  const Intrinsics K = c.camera.scaled(static_cast<float>(c.compute_ratio));
  for (int l = 0; l < 3; ++l) {
    const Intrinsics Kl = K.level(l);
    const int w = c.compute_width() >> l, h = c.compute_height() >> l;
    if (!(Kl.fx > 1.0f) || !(Kl.fy > 1.0f)) {
      p.add("camera focal lengths at pyramid level " + std::to_string(l) + " (" + std::to_string(Kl.fx) + ", " +
            std::to_string(Kl.fy) + " px) must be above 1 px (--camera / --ratio)");
      return;
    }
    const float ray_x = std::max(std::fabs(Kl.cx), std::fabs(static_cast<float>(w - 1) - Kl.cx)) / Kl.fx;
    const float ray_y = std::max(std::fabs(Kl.cy), std::fabs(static_cast<float>(h - 1) - Kl.cy)) / Kl.fy;
    if (!(ray_x < 8.0f) || !(ray_y < 8.0f)) {
      p.add("camera: rays beyond +-8 (a field of view over 165 degrees) do not fit the design's ray_t (--camera)");
      return;
    }
  }
}

}  // namespace

std::vector<std::string> unsupported(Kernel k, Schedule s, const Config& c) {
  using namespace hw;
  Problems p;
  p.prefix = std::string(schedule_name(s)) + " " + kernel_name(k) + ": ";
  const int cw = c.compute_width(), ch = c.compute_height();
  // Every schedule: the windows there are kernels for (ref and fast have 3x3, 5x5 and 7x7).
  if (k == Kernel::bilateral_filter && (c.bilateral_radius < 1 || c.bilateral_radius > 3))
    p.add("bilateral_radius " + std::to_string(c.bilateral_radius) + " must be 1, 2 or 3");
  if (k == Kernel::bilateral_filter && !(std::isfinite(c.bilateral_e_delta_m) && c.bilateral_e_delta_m > 0))
    p.add("bilateral_e_delta " + std::to_string(c.bilateral_e_delta_m) + " m must be positive and finite");
  if (s != Schedule::hw) return p.lines;

  switch (k) {
    case Kernel::mm2m_sample:
      p.fit_size("input size", c.input_width, c.input_height, kMm2mMaxCols, kMm2mMaxRows);
      break;
    case Kernel::bilateral_filter:
      if (c.bilateral_radius != 1 && c.bilateral_radius != 2)
        p.add("bilateral_radius " + std::to_string(c.bilateral_radius) + " has no design (built: 1 for 3x3, 2 for 5x5)");
      // bf_inv_t holds 1 / (2 e_delta^2) below 16384 (hw_types.hpp).
      if (!(c.bilateral_e_delta_m >= 0.006f))
        p.add("bilateral_e_delta " + std::to_string(c.bilateral_e_delta_m) + " m is below the design's 0.006 m");
      p.fit_size("compute size", cw, ch, kBilateralMaxCols, kBilateralMaxRows);
      break;
    case Kernel::half_sample: p.fit_size("compute size", cw, ch, kHalfSampleMaxCols, kHalfSampleMaxRows); break;
    case Kernel::depth2vertex:
      p.fit_size("compute size", cw, ch, kDepth2VertexMaxCols, kDepth2VertexMaxRows);
      depth2vertex_hw(p, c);
      break;
    case Kernel::vertex2normal: p.fit_size("compute size", cw, ch, kVertex2NormalMaxCols, kVertex2NormalMaxRows); break;
    case Kernel::track: p.fit_size("compute size", cw, ch, kTrackMaxCols, kTrackMaxRows); break;
    case Kernel::reduce: p.fit("compute pixels", cw * ch, kReduceMaxPixels); break;
    case Kernel::integrate:
      p.fit_size("compute size", cw, ch, kIntegrateMaxCols, kIntegrateMaxRows);
      p.fit("volume-resolution", c.volume_resolution, kIntegrateMaxResolution);
      break;
    case Kernel::raycast:
      p.fit_size("compute size", cw, ch, kRaycastMaxCols, kRaycastMaxRows);
      p.fit("volume-resolution", c.volume_resolution, kRaycastMaxRes);
      break;
    case Kernel::update_pose:
    case Kernel::check_pose: break;  // no design: hw runs ref
  }
  return p.lines;
}

void check_schedules_support(const ScheduleTable& t, const Config& c) {
  std::string msg;
  for (int k = 0; k < kKernelCount; ++k)
    for (const std::string& line : unsupported(static_cast<Kernel>(k), t[static_cast<Kernel>(k)], c))
      msg += (msg.empty() ? "" : "; ") + line;
  if (!msg.empty()) throw InputError("unsupported configuration: " + msg);
}

}  // namespace hf
