# Vitis HLS project for reduce: C simulation, synthesis and C/RTL co-simulation of reduce_top
# (src/kernels/reduce/reduce_top.cpp) for the target of hls/settings.tcl.
# Run from anywhere: vitis_hls -f hls/reduce/run_hls.tcl (project: hls/reduce/hls_reduce/)
source [file join [file dirname [info script]] .. settings.tcl]
hf_run_hls reduce reduce_top {src/kernels/reduce/reduce_top.cpp} {reduce_tb.cpp}
exit
