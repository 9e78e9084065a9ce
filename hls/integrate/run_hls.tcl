# Vitis HLS project for integrate: C simulation, synthesis and C/RTL co-simulation of integrate_top
# (src/kernels/integrate/integrate_top.cpp) on the thesis's Zynq-7020 at 100 MHz.
# Run from anywhere: vitis_hls -f hls/integrate/run_hls.tcl
set here [file dirname [info script]]
set repo [file normalize [file join $here .. ..]]
set cflags "-std=c++14 -I$repo/src -I$repo/include"

open_project -reset integrate_prj
set_top integrate_top
add_files $repo/src/kernels/integrate/integrate_top.cpp -cflags $cflags
add_files -tb $here/integrate_tb.cpp -cflags $cflags
open_solution -reset solution1
set_part xc7z020clg484-1
create_clock -period 10
csim_design
csynth_design
cosim_design
exit
