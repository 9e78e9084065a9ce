# Vitis HLS project for raycast: C simulation, synthesis and C/RTL co-simulation of raycast_top
# (src/kernels/raycast/raycast_top.cpp) on the thesis's Zynq-7020 at 100 MHz. The testbench casts an
# analytic sphere TSDF (64^3, 64x48 rays: the m_axi depths in the top).
# Run from anywhere: vitis_hls -f hls/raycast/run_hls.tcl
set here [file dirname [info script]]
set repo [file normalize [file join $here .. ..]]
set cflags "-std=c++14 -I$repo/src -I$repo/include"

open_project -reset raycast_prj
set_top raycast_top
add_files $repo/src/kernels/raycast/raycast_top.cpp -cflags $cflags
add_files -tb $here/raycast_tb.cpp -cflags $cflags
open_solution -reset solution1
set_part xc7z020clg484-1
create_clock -period 10
csim_design
csynth_design
cosim_design
exit
