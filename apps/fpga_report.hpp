#pragma once
// What `hlsfusion fpga` shows: the model's figures beside the thesis's (where it has them) as
// text, the same as JSON, and the schedule as a Gantt chart.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "fpga/arch/architectures.hpp"
#include "fpga/model/soc_model.hpp"

namespace hf::cli {

/// printf of one number, as a string (the reports' cells).
std::string fmt(const char* format, double v);

/// True when the options are the thesis's setup (zynq7020 at 100 MHz, 640x480, ratio 2, 3 levels),
/// so its measured figures apply.
bool thesis_setup(const fpga::ModelOptions& o, double clock_mhz);

/// The report printed for one architecture.
std::string fpga_text_report(const fpga::ModelOptions& o, const fpga::ModelResult& r);

/// The JSON of one architecture: arch, part, initiation_interval_ms, iteration_latency_ms, fps,
/// bottleneck, kernels [{name, isolated_ms, start_ms, end_ms, ...}], utilisation, thesis figures.
nlohmann::json fpga_json(const fpga::ModelOptions& o, const fpga::ModelResult& r);

/// Markdown tables of the models run (and their --verify counts, when given): table 5.4 with the
/// thesis's figures beside the model's, and table 5.2 for coexistence.
std::string fpga_markdown(const std::vector<std::pair<fpga::ModelOptions, fpga::ModelResult>>& runs,
                          const std::vector<fpga::VerifyCounts>& verified);

/// Markdown of one part's `--arch full` / `--select` JSON (fpga_full_markdown.cpp).
std::string full_markdown(const nlohmann::json& part);
std::string select_markdown(const nlohmann::json& part);

/// The schedule of the first `frames` frames as a PNG: a row per accelerator / stage and DMA.
void write_fpga_gantt(const std::string& path, const fpga::ModelResult& r, int frames);

}  // namespace hf::cli
