#pragma once
#include <memory>

#include "commands.hpp"
#include "hlsfusion/config.hpp"
#include "io/dataset.hpp"
#include "io/synthetic/synthetic.hpp"

namespace hf::cli {

/// Opens --synthetic or --dataset with the user's overrides; throws UsageError / InputError.
std::unique_ptr<io::Dataset> open_source(const SourceOptions& o);

/// The dataset's image size and camera into a config (the parts no flag overrides).
void apply_dataset(Config& cfg, const io::DatasetInfo& info);

}  // namespace hf::cli
