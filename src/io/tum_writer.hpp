#pragma once
// Writes any Dataset as a TUM RGB-D folder: depth/<timestamp>.png (16-bit, 5000 units/m),
// depth.txt, groundtruth.txt (when the dataset has one) and camera.txt with the intrinsics
// (not part of TUM; our reader uses it when present).
#include <functional>
#include <string>

#include "io/dataset.hpp"

namespace hf::io {

/// Writes frames [0, n) (n = 0: all). `progress(i, n)` is called after each frame when set.
void write_tum_folder(const std::string& dir, Dataset& data, size_t n = 0,
                      const std::function<void(size_t, size_t)>& progress = {});

}  // namespace hf::io
