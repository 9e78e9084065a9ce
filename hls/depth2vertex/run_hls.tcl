# Vitis HLS project for depth2vertex: C simulation, synthesis and C/RTL co-simulation of depth2vertex_top
# (src/kernels/depth2vertex/depth2vertex_top.cpp) for the target of hls/settings.tcl.
# Run from anywhere: vitis_hls -f hls/depth2vertex/run_hls.tcl (project: hls/depth2vertex/hls_depth2vertex/)
source [file join [file dirname [info script]] .. settings.tcl]
hf_run_hls depth2vertex depth2vertex_top {src/kernels/depth2vertex/depth2vertex_top.cpp} {depth2vertex_tb.cpp}
exit
