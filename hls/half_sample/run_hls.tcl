# Vitis HLS project for half_sample: C simulation, synthesis and C/RTL co-simulation of half_sample_top
# (src/kernels/half_sample/half_sample_top.cpp) for the target of hls/settings.tcl.
# Run from anywhere: vitis_hls -f hls/half_sample/run_hls.tcl (project: hls/half_sample/hls_half_sample/)
source [file join [file dirname [info script]] .. settings.tcl]
hf_run_hls half_sample half_sample_top {src/kernels/half_sample/half_sample_top.cpp} {half_sample_tb.cpp}
exit
