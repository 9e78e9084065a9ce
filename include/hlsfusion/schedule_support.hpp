#pragma once
// Asks each kernel's schedule, once before the first frame, whether it can run a configuration:
// a hw design's compile-time maxima, the bilateral radii a schedule has, e_delta's range, ... An
// unsupported configuration is then rejected at start with a message naming the parameter,
// instead of an error in the middle of a run (or while writing its outputs).
#include <string>
#include <vector>

#include "hlsfusion/config.hpp"
#include "hlsfusion/kernels.hpp"

namespace hf {

/// Why schedule `s` of kernel `k` cannot run configuration `c` inside the pipeline (compute size,
/// pyramid levels, volume): one line per problem, "<schedule> <kernel>: <parameter> ...";
/// empty when it can. `c` must already pass Config::validate().
std::vector<std::string> unsupported(Kernel k, Schedule s, const Config& c);

/// Every kernel of the table against `c`; throws InputError listing every problem.
void check_schedules_support(const ScheduleTable& t, const Config& c);

}  // namespace hf
