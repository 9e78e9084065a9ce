# Vitis HLS project for the HLS-level architecture (src/fpga/arch/arch_hls_top.cpp, thesis listing
# 5.1): C simulation against the per-kernel designs (arch_hls_tb.cpp), synthesis and C/RTL
# co-simulation of one top, arch_hls_top (3x3 bilateral) by default, for the target of
# hls/settings.tcl. Another top of the file: vitis_hls -f run_hls.tcl -tclargs arch_hls_5x5_top
# Run from anywhere: vitis_hls -f hls/arch_hls/run_hls.tcl (project: hls/arch_hls/hls_arch_hls/)
source [file join [file dirname [info script]] .. settings.tcl]
set top arch_hls_top
if {[info exists argv] && [llength $argv] > 0} { set top [lindex $argv 0] }
hf_run_hls arch_hls $top {src/fpga/arch/arch_hls_top.cpp} {arch_hls_tb.cpp}
exit
