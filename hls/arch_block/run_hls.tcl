# Vitis HLS projects for the block-level architecture's IP cores (src/fpga/arch/arch_block_top.cpp,
# thesis figure 5.12): each kernel behind AXI-Stream ports plus the row-aware width converters, one
# project per IP core (hls/arch_block/hls_arch_block_<ip>/), each C-simulated against the per-kernel
# designs (arch_block_tb.cpp), synthesised and co-simulated for the target of hls/settings.tcl.
# Vivado's block design instantiates them beside its own DMA, switch and broadcaster IP: add the
# export step, HF_HLS_STEPS="csim csynth cosim export". Some IPs only:
#   vitis_hls -f hls/arch_block/run_hls.tcl -tclargs half_sample_ip depth2vertex_ip
source [file join [file dirname [info script]] .. settings.tcl]
set tops {mm2m_sample_ip bilateral_filter_3x3_ip bilateral_filter_5x5_ip half_sample_ip depth2vertex_ip
          vertex2normal_ip dwc_unpack4_ip dwc_unpack2_ip dwc_pack4_ip}
if {[info exists argv] && [llength $argv] > 0} { set tops $argv }
foreach top $tops {
  hf_run_hls arch_block_$top $top {src/fpga/arch/arch_block_top.cpp} {arch_block_tb.cpp}
  close_project
}
exit
