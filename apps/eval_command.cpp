// `hlsfusion eval`: ATE and RPE of a TUM trajectory against ground truth.
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "eval/reconstruction_error.hpp"
#include "eval/trajectory_error.hpp"
#include "io/outputs.hpp"
#include "io/synthetic/synthetic.hpp"
#include "io/trajectory_io.hpp"

namespace hf::cli {

void add_eval_command(CLI::App& app, EvalOptions& o) {
  app.add_option("--estimate", o.estimate, "Estimated trajectory (TUM format)")->required();
  app.add_option("--groundtruth", o.groundtruth, "Ground-truth trajectory (TUM format)")->required();
  app.add_option("--max-dt", o.max_dt, "Largest timestamp difference for a match, seconds")->capture_default_str();
  app.add_option("--json", o.json, "Also write the numbers as JSON");
  app.add_option("--scene", o.scene, "Synthetic room layout --mesh is scored against (living_room, office)")->capture_default_str();
  app.add_option("--mesh", o.mesh,
                 "Score this mesh (PLY, in the estimate's frame, e.g. a run's mesh.ply) against the synthetic scene; "
                 "the ground truth must be the synthetic sequence's");
}

int eval_command(const EvalOptions& o) {
  const Trajectory est = io::read_tum_trajectory(o.estimate);
  const Trajectory gt = io::read_tum_trajectory(o.groundtruth);
  const auto matches = eval::associate(est, gt, o.max_dt);
  if (matches.size() < 3)
    throw InputError(o.estimate + ": only " + std::to_string(matches.size()) + " of " + std::to_string(est.size()) +
                     " poses match " + o.groundtruth + " within " + std::to_string(o.max_dt) +
                     " s (need 3; do the timestamps use the same clock?)");
  const eval::AteResult a = eval::ate(est, gt, o.max_dt);
  const eval::RpeResult r = eval::rpe(est, gt, 1, o.max_dt);
  std::printf("matched poses   %zu of %zu\n", a.matched, est.size());
  std::printf("ATE rmse        %.6f m\nATE mean        %.6f m\nATE median      %.6f m\nATE max         %.6f m\n",
              a.rmse_m, a.mean_m, a.median_m, a.max_m);
  std::printf("RPE trans rmse  %.6f m (per frame)\nRPE rot rmse    %.6f deg (per frame)\n", r.trans_rmse_m,
              r.rot_rmse_deg);
  nlohmann::json j = {{"matched", a.matched},      {"ate_rmse_m", a.rmse_m},    {"ate_mean_m", a.mean_m},
                      {"ate_median_m", a.median_m}, {"ate_max_m", a.max_m},      {"rpe_trans_m", r.trans_rmse_m},
                      {"rpe_rot_deg", r.rot_rmse_deg}};
  if (!o.mesh.empty()) {
    // The estimate's frame is tied to the scene by the first matched pose (no fitting involved).
    const auto& [ie, ig] = matches.front();
    const Eigen::Matrix4d to_scene = gt[ig].pose * est[ie].pose.inverse();
    const eval::Mesh mesh = eval::transformed(io::read_ply_vertices(o.mesh), to_scene);
    const io::SyntheticScene scene(io::parse_scene_layout(o.scene));
    const eval::ReconstructionError e = eval::reconstruction_error(
        mesh, [&](const Eigen::Vector3f& q) { return scene.sdf(q); }, scene.sample_surface(100000));
    std::printf("mesh vertices   %zu\nrecon mean |sdf| %.6f m\nrecon p95 |sdf| %.6f m\ncompleteness    %.2f %% (< %.2f m)\n",
                e.vertices, e.mean_abs_sdf_m, e.p95_abs_sdf_m, 100 * e.completeness, e.threshold_m);
    j["recon_mean_abs_m"] = e.mean_abs_sdf_m;
    j["recon_p95_abs_m"] = e.p95_abs_sdf_m;
    j["recon_completeness"] = e.completeness;
  }
  if (!o.json.empty()) write_json(o.json, j);
  return 0;
}

}  // namespace hf::cli
