# Vitis HLS project for vertex2normal: C simulation, synthesis and C/RTL co-simulation of vertex2normal_top
# (src/kernels/vertex2normal/vertex2normal_top.cpp) for the target of hls/settings.tcl.
# Run from anywhere: vitis_hls -f hls/vertex2normal/run_hls.tcl (project: hls/vertex2normal/hls_vertex2normal/)
source [file join [file dirname [info script]] .. settings.tcl]
hf_run_hls vertex2normal vertex2normal_top {src/kernels/vertex2normal/vertex2normal_top.cpp} {vertex2normal_tb.cpp}
exit
