#pragma once
// Kinect v1 depth noise as pure per-pixel functions (docs/synthetic.md, SPEC.md "Sensor noise").
// The structured-light sensor measures disparity d = f b / z against a reference pattern, with
// sub-pixel noise and 1/8 px quantisation; depth is f b / d, so its error grows as z^2.
#include <algorithm>
#include <cmath>

namespace hf::io::synth {

/// Depth from a noisy, quantised disparity: d = f b / z; d' = d + sigma_d n; d'' = q round(d' / q)
/// (q = 0: no quantisation); z' = f b / d'' (Khoshelham & Oude Elberink 2012, eq. 9-10;
/// Kinect v1 disparity has 1/8 px steps). Returns 0 when the disparity is not positive.
inline float disparity_noisy_depth(float z, float fb, float sigma_d, float quant, float n) {
  double d = static_cast<double>(fb) / z + sigma_d * n;
  if (quant > 0.0f) d = quant * std::round(d / quant);
  if (d <= 0.0) return 0.0f;
  return static_cast<float>(fb / d);
}

/// First-order axial noise of disparity_noisy_depth: sigma_z = z^2 / (f b) sigma_d
/// (Khoshelham & Oude Elberink 2012, eq. 15); quantisation adds q^2/12 to sigma_d^2.
inline float predicted_sigma_z(float z, float fb, float sigma_d, float quant = 0.0f) {
  return z * z / fb * std::sqrt(sigma_d * sigma_d + quant * quant / 12.0f);
}

/// Measured Kinect v1 axial noise at normal incidence, sigma_z = 0.0012 + 0.0019 (z - 0.4)^2 m
/// (Nguyen, Izadi & Lovell 2012, eq. 6) — the reference the disparity model is compared with.
inline float nguyen_sigma_z(float z) { return 0.0012f + 0.0019f * (z - 0.4f) * (z - 0.4f); }

/// Probability that a pixel is missing at incidence angle theta (between the surface normal and
/// the reversed ray): 0 below ramp_start, rising linearly to 1 at full (a step when full <= start).
inline float grazing_dropout_probability(float theta_deg, float ramp_start_deg, float full_deg) {
  if (full_deg <= ramp_start_deg) return theta_deg >= full_deg ? 1.0f : 0.0f;
  return std::clamp((theta_deg - ramp_start_deg) / (full_deg - ramp_start_deg), 0.0f, 1.0f);
}

}  // namespace hf::io::synth
