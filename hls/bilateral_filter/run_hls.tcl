# Vitis HLS project for bilateral_filter: C simulation, synthesis and C/RTL co-simulation of bilateral_filter_top
# (src/kernels/bilateral_filter/bilateral_filter_top.cpp) on the thesis's Zynq-7020 at 100 MHz.
# Run from anywhere: vitis_hls -f hls/bilateral_filter/run_hls.tcl
set here [file dirname [info script]]
set repo [file normalize [file join $here .. ..]]
set cflags "-std=c++14 -I$repo/src -I$repo/include"

open_project -reset hls_bilateral_filter
set_top bilateral_filter_top
add_files $repo/src/kernels/bilateral_filter/bilateral_filter_top.cpp -cflags $cflags
add_files -tb $here/bilateral_filter_tb.cpp -cflags $cflags
open_solution -reset solution1
set_part xc7z020clg484-1
create_clock -period 10
csim_design
csynth_design
cosim_design
exit
