# Vitis HLS project for mm2m_sample: C simulation, synthesis and C/RTL co-simulation of mm2m_sample_top
# (src/kernels/mm2m_sample/mm2m_sample_top.cpp) on the thesis's Zynq-7020 at 100 MHz.
# Run from anywhere: vitis_hls -f hls/mm2m_sample/run_hls.tcl
set here [file dirname [info script]]
set repo [file normalize [file join $here .. ..]]
set cflags "-std=c++14 -I$repo/src -I$repo/include"

open_project -reset hls_mm2m_sample
set_top mm2m_sample_top
add_files $repo/src/kernels/mm2m_sample/mm2m_sample_top.cpp -cflags $cflags
add_files -tb $here/mm2m_sample_tb.cpp -cflags $cflags
open_solution -reset solution1
set_part xc7z020clg484-1
create_clock -period 10
csim_design
csynth_design
cosim_design
exit
