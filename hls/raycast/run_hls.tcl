# Vitis HLS project for raycast: C simulation, synthesis and C/RTL co-simulation of raycast_top
# (src/kernels/raycast/raycast_top.cpp) for the target of hls/settings.tcl. The testbench casts an
# analytic sphere TSDF (64^3, 64x48 rays; the m_axi depths are the maxima of src/hw/hw_limits.hpp).
# Run from anywhere: vitis_hls -f hls/raycast/run_hls.tcl (project: hls/raycast/hls_raycast/)
source [file join [file dirname [info script]] .. settings.tcl]
hf_run_hls raycast raycast_top {src/kernels/raycast/raycast_top.cpp} {raycast_tb.cpp}
exit
