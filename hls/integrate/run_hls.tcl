# Vitis HLS project for integrate: C simulation, synthesis and C/RTL co-simulation of integrate_top
# (src/kernels/integrate/integrate_top.cpp) for the target of hls/settings.tcl.
# Run from anywhere: vitis_hls -f hls/integrate/run_hls.tcl (project: hls/integrate/hls_integrate/)
source [file join [file dirname [info script]] .. settings.tcl]
hf_run_hls integrate integrate_top {src/kernels/integrate/integrate_top.cpp} {integrate_tb.cpp}
exit
