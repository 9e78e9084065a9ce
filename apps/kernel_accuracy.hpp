#pragma once
// `hlsfusion kernels --accuracy`: every hw kernel against ref on the same inputs (ref's own
// upstream outputs, so errors do not compound), on real frames, with the cost model beside it.
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"

namespace hf::cli {

/// Runs the comparison and returns the JSON of the CLI contract (kernel -> statistics); prints
/// the table to stdout.
nlohmann::json run_kernel_accuracy(const KernelsOptions& o, std::string& markdown);

}  // namespace hf::cli
