# Vitis HLS project for bilateral_filter: C simulation, synthesis and C/RTL co-simulation of bilateral_filter_top
# (src/kernels/bilateral_filter/bilateral_filter_top.cpp) for the target of hls/settings.tcl.
# Run from anywhere: vitis_hls -f hls/bilateral_filter/run_hls.tcl (project: hls/bilateral_filter/hls_bilateral_filter/)
source [file join [file dirname [info script]] .. settings.tcl]
hf_run_hls bilateral_filter bilateral_filter_top {src/kernels/bilateral_filter/bilateral_filter_top.cpp} {bilateral_filter_tb.cpp}
exit
