#pragma once
// `hlsfusion kernels --end-to-end`: the full SLAM loop with one hw kernel swapped in at a time
// (the rest ref), and with all of them, scored against the all-ref run on the same frames.
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"

namespace hf::cli {

/// Returns the JSON of the CLI contract (swapped kernel or `all` -> scores); prints the table.
nlohmann::json run_kernel_end_to_end(const KernelsOptions& o, std::string& markdown);

}  // namespace hf::cli
