#pragma once
// The shape checks every non-ref schedule runs on its inputs before touching their memory: an
// Image whose width x height disagrees with what it holds, or a Volume whose voxel count is not
// resolution^3, is rejected with an InputError naming the kernel and the numbers.
#include <cstddef>
#include <string>

#include "hlsfusion/types.hpp"

namespace hf {

/// Throws InputError("<kernel>: <what> is WxH but holds N <unit>") unless the image holds
/// width x height elements with both sizes >= 0.
template <class T>
void check_image_shape(const std::string& kernel, const char* what, const Image<T>& image,
                       const char* unit = "pixels") {
  if (image.width < 0 || image.height < 0 ||
      image.size() != static_cast<size_t>(image.width) * static_cast<size_t>(image.height))
    throw InputError(kernel + ": " + what + " is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                     " but holds " + std::to_string(image.size()) + " " + unit);
}

/// Throws InputError unless the volume holds resolution^3 > 0 voxels.
inline void check_volume_shape(const std::string& kernel, const Volume& vol) {
  const long long n = vol.resolution;
  if (n <= 0 || vol.voxels.size() != static_cast<size_t>(n * n * n))
    throw InputError(kernel + ": volume of resolution " + std::to_string(n) + " holds " +
                     std::to_string(vol.voxels.size()) + " voxels (needs resolution^3 > 0)");
}

}  // namespace hf
