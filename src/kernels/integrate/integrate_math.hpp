#pragma once
// TSDF fusion of one depth map (Curless & Levoy 1996; Newcombe 2011 eq. 9-11; SLAMBench
// integrateKernel, SPEC integrate). The equations live in integrate_voxel_math.hpp (which the
// synthesizable hw schedule includes); this header adds the host's square root.
#include <cmath>

#include "kernels/integrate/integrate_voxel_math.hpp"

namespace hf {

/// integrate_sdf with std::sqrt: sdf = (D - z) * sqrt(1 + (x/z)^2 + (y/z)^2).
template <class T>
inline T integrate_sdf(T depth, const Vec3<T>& p_cam) {
  return integrate_sdf(depth, p_cam, [](T x) {
    using std::sqrt;
    return sqrt(x);
  });
}

}  // namespace hf
