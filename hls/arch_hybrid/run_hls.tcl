# Vitis HLS project for the hybrid architecture (src/fpga/arch/arch_hybrid_top.cpp): the HLS-level
# top with its 256-bit element split over 2 or 4 DMAs. C simulation against the per-kernel designs
# (arch_hybrid_tb.cpp), synthesis and C/RTL co-simulation of arch_hybrid2_top by default, for the
# target of hls/settings.tcl. Another top: vitis_hls -f run_hls.tcl -tclargs arch_hybrid4_top
# Run from anywhere: vitis_hls -f hls/arch_hybrid/run_hls.tcl (project: hls/arch_hybrid/hls_arch_hybrid/)
source [file join [file dirname [info script]] .. settings.tcl]
set top arch_hybrid2_top
if {[info exists argv] && [llength $argv] > 0} { set top [lindex $argv 0] }
hf_run_hls arch_hybrid $top {src/fpga/arch/arch_hybrid_top.cpp} {arch_hybrid_tb.cpp}
exit
