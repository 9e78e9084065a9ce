# Vitis HLS project for track: C simulation, synthesis and C/RTL co-simulation of track_top
# (src/kernels/track/track_top.cpp) for the target of hls/settings.tcl.
# Run from anywhere: vitis_hls -f hls/track/run_hls.tcl (project: hls/track/hls_track/)
source [file join [file dirname [info script]] .. settings.tcl]
hf_run_hls track track_top {src/kernels/track/track_top.cpp} {track_tb.cpp}
exit
