#include "hlsfusion/config.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

namespace hf {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("invalid parameter: " + what);
}

}  // namespace

void Config::validate() const {
  require(input_width > 0 && input_height > 0, "input size must be positive (got " + std::to_string(input_width) +
                                                   "x" + std::to_string(input_height) + ")");
  require(compute_ratio == 1 || compute_ratio == 2 || compute_ratio == 4 || compute_ratio == 8,
          "ratio must be 1, 2, 4 or 8 (got " + std::to_string(compute_ratio) + ")");
  require(input_width % compute_ratio == 0 && input_height % compute_ratio == 0,
          "ratio " + std::to_string(compute_ratio) + " does not divide the input size " + std::to_string(input_width) +
              "x" + std::to_string(input_height));
  // The 3-level pyramid halves twice more: the compute size must stay divisible by 4.
  require(compute_width() % 4 == 0 && compute_height() % 4 == 0 && compute_width() >= 16 && compute_height() >= 16,
          "compute size " + std::to_string(compute_width()) + "x" + std::to_string(compute_height()) +
              " must be divisible by 4 and at least 16x16 for the 3-level pyramid");
  require(std::isfinite(camera.fx) && std::isfinite(camera.fy) && camera.fx > 0 && camera.fy > 0,
          "camera focal lengths must be positive");
  require(std::isfinite(camera.cx) && std::isfinite(camera.cy), "camera principal point must be finite");
  require(volume_resolution >= 8 && volume_resolution <= 1024,
          "volume-resolution must be in [8, 1024] (got " + std::to_string(volume_resolution) + ")");
  require(std::isfinite(volume_size_m) && volume_size_m > 0, "volume-size must be positive metres");
  for (int i = 0; i < 3; ++i)
    require(std::isfinite(init_pose[i]), "init-pose must be finite");
  require(tracking_rate >= 1, "tracking-rate must be >= 1");
  require(integration_rate >= 1, "integration-rate must be >= 1");
  require(rendering_rate >= 1, "rendering-rate must be >= 1");
  require(std::isfinite(mu_m) && mu_m > 0, "mu must be positive metres (got " + std::to_string(mu_m) + ")");
  require(mu_m < volume_size_m, "mu must be smaller than the volume size");
  require(max_weight >= 1 && max_weight <= 32767, "max_weight must be in [1, 32767]");
  require(bilateral_radius >= 1 && bilateral_radius <= 3, "bilateral_radius must be 1, 2 or 3");
  require(bilateral_gaussian_delta > 0, "bilateral_gaussian_delta must be positive");
  require(bilateral_e_delta_m > 0, "bilateral_e_delta must be positive");
  for (int i = 0; i < 3; ++i) require(pyramid_iterations[i] >= 0 && pyramid_iterations[i] <= 1000, "pyramid iterations must be in [0, 1000]");
  require(icp_threshold >= 0, "icp_threshold must be >= 0");
  require(dist_threshold_m > 0, "dist_threshold must be positive");
  require(normal_threshold >= -1 && normal_threshold <= 1, "normal_threshold must be in [-1, 1]");
  require(track_threshold >= 0 && track_threshold <= 1, "track_threshold must be in [0, 1]");
  require(max_residual_rms_m > 0, "max_residual_rms must be positive");
  require(near_plane_m > 0 && far_plane_m > near_plane_m, "near/far planes must satisfy 0 < near < far");
}

void to_json(nlohmann::json& j, const Config& c) {
  j = nlohmann::json{
      {"input_width", c.input_width},
      {"input_height", c.input_height},
      {"camera", {c.camera.fx, c.camera.fy, c.camera.cx, c.camera.cy}},
      {"compute_ratio", c.compute_ratio},
      {"volume_resolution", c.volume_resolution},
      {"volume_size_m", c.volume_size_m},
      {"init_pose", {c.init_pose.x(), c.init_pose.y(), c.init_pose.z()}},
      {"init_pose_auto", c.init_pose_auto},
      {"tracking_rate", c.tracking_rate},
      {"integration_rate", c.integration_rate},
      {"rendering_rate", c.rendering_rate},
      {"mu_m", c.mu_m},
      {"max_weight", c.max_weight},
      {"bilateral_radius", c.bilateral_radius},
      {"bilateral_gaussian_delta", c.bilateral_gaussian_delta},
      {"bilateral_e_delta_m", c.bilateral_e_delta_m},
      {"pyramid_iterations", {c.pyramid_iterations[0], c.pyramid_iterations[1], c.pyramid_iterations[2]}},
      {"icp_threshold", c.icp_threshold},
      {"dist_threshold_m", c.dist_threshold_m},
      {"normal_threshold", c.normal_threshold},
      {"track_threshold", c.track_threshold},
      {"max_residual_rms_m", c.max_residual_rms_m},
      {"near_plane_m", c.near_plane_m},
      {"far_plane_m", c.far_plane_m},
  };
}

void from_json(const nlohmann::json& j, Config& c) {
  if (!j.is_object()) throw InputError("config must be a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    const auto& v = it.value();
    // Every number must fit its field before the cast: converting an out-of-range double to
    // float or int is undefined behaviour (found by fuzz/config_json_fuzz.cpp).
    auto to_float = [&](const nlohmann::json& e) {
      if (!e.is_number()) throw InputError("config key '" + k + "' must hold numbers");
      const double d = e.get<double>();
      if (!(std::fabs(d) <= std::numeric_limits<float>::max()))
        throw InputError("config key '" + k + "' is out of range (" + std::to_string(d) + ")");
      return static_cast<float>(d);
    };
    auto to_int = [&](const nlohmann::json& e) {
      if (!e.is_number()) throw InputError("config key '" + k + "' must hold numbers");
      const double d = e.get<double>();
      if (d != std::floor(d)) throw InputError("config key '" + k + "' must be an integer");
      if (!(d >= std::numeric_limits<int>::min() && d <= std::numeric_limits<int>::max()))
        throw InputError("config key '" + k + "' is out of range (" + std::to_string(d) + ")");
      return static_cast<int>(d);
    };
    auto num_array = [&](size_t n) {
      if (!v.is_array() || v.size() != n) throw InputError("config key '" + k + "' must be an array of " + std::to_string(n) + " numbers");
      std::vector<float> out;
      for (const auto& e : v) out.push_back(to_float(e));
      return out;
    };
    auto num = [&]() {
      if (!v.is_number()) throw InputError("config key '" + k + "' must be a number");
      return to_float(v);
    };
    auto integer = [&]() {
      if (!v.is_number()) throw InputError("config key '" + k + "' must be a number");
      return to_int(v);
    };
    if (k == "input_width") c.input_width = integer();
    else if (k == "input_height") c.input_height = integer();
    else if (k == "camera") { auto a = num_array(4); c.camera = {a[0], a[1], a[2], a[3]}; }
    else if (k == "compute_ratio") c.compute_ratio = integer();
    else if (k == "volume_resolution") c.volume_resolution = integer();
    else if (k == "volume_size_m") c.volume_size_m = static_cast<float>(num());
    else if (k == "init_pose") { auto a = num_array(3); c.init_pose = {a[0], a[1], a[2]}; }
    else if (k == "init_pose_auto") {
      if (!v.is_boolean()) throw InputError("config key 'init_pose_auto' must be true or false");
      c.init_pose_auto = v.get<bool>();
    }
    else if (k == "tracking_rate") c.tracking_rate = integer();
    else if (k == "integration_rate") c.integration_rate = integer();
    else if (k == "rendering_rate") c.rendering_rate = integer();
    else if (k == "mu_m") c.mu_m = static_cast<float>(num());
    else if (k == "max_weight") c.max_weight = integer();
    else if (k == "bilateral_radius") c.bilateral_radius = integer();
    else if (k == "bilateral_gaussian_delta") c.bilateral_gaussian_delta = static_cast<float>(num());
    else if (k == "bilateral_e_delta_m") c.bilateral_e_delta_m = static_cast<float>(num());
    else if (k == "pyramid_iterations") {
      if (!v.is_array() || v.size() != 3) throw InputError("config key '" + k + "' must be an array of 3 numbers");
      for (int i = 0; i < 3; ++i) c.pyramid_iterations[i] = to_int(v[i]);
    }
    else if (k == "icp_threshold") c.icp_threshold = static_cast<float>(num());
    else if (k == "dist_threshold_m") c.dist_threshold_m = static_cast<float>(num());
    else if (k == "normal_threshold") c.normal_threshold = static_cast<float>(num());
    else if (k == "track_threshold") c.track_threshold = static_cast<float>(num());
    else if (k == "max_residual_rms_m") c.max_residual_rms_m = static_cast<float>(num());
    else if (k == "near_plane_m") c.near_plane_m = static_cast<float>(num());
    else if (k == "far_plane_m") c.far_plane_m = static_cast<float>(num());
    else throw InputError("unknown config key '" + k + "'");
  }
}

void load_config_file(const std::string& path, Config& c) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open config file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  try {
    from_json(j, c);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace hf
