#pragma once
// Reconstruction error against an exact surface given as a signed distance function.
#include <functional>
#include <vector>

#include "eval/mesh.hpp"

namespace hf::eval {

struct ReconstructionError {
  size_t vertices = 0;
  double mean_abs_sdf_m = 0;   ///< mean |sdf| at mesh vertices (accuracy)
  double p95_abs_sdf_m = 0;    ///< 95th percentile |sdf| at mesh vertices
  double completeness = 0;     ///< fraction of surface samples within `threshold_m` of a mesh vertex
  double threshold_m = 0;
};

/// `mesh` must already be in the sdf's frame.
ReconstructionError reconstruction_error(const Mesh& mesh,
                                         const std::function<float(const Eigen::Vector3f&)>& sdf,
                                         const std::vector<Eigen::Vector3f>& surface_samples,
                                         double threshold_m = 0.05);

}  // namespace hf::eval
