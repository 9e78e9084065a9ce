#pragma once
#include <memory>

#include "commands.hpp"
#include "io/dataset.hpp"
#include "io/synthetic/synthetic.hpp"

namespace hf::cli {

/// Opens --synthetic or --dataset with the user's overrides; throws UsageError / InputError.
std::unique_ptr<io::Dataset> open_source(const SourceOptions& o);

}  // namespace hf::cli
