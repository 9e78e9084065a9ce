# Vitis HLS project for the hls architecture (src/fpga/arch/arch_hls_top.cpp, thesis chapter 5):
# C simulation of every top of the file against the per-kernel designs (arch_hls_tb.cpp), then
# synthesis and C/RTL co-simulation of one top, arch_hls_top by default; another of the file's tops
# with: vitis_hls -f run_hls.tcl -tclargs <top>
# Part and clock from ../settings.tcl when present, else the thesis's Zynq-7020 at 100 MHz (10 ns).
# Run from anywhere: vitis_hls -f hls/arch_hls/run_hls.tcl
set here [file dirname [info script]]
set repo [file normalize [file join $here .. ..]]
set cflags "-std=c++14 -I$repo/src -I$repo/include"
set top arch_hls_top
if {[info exists argv] && [llength $argv] > 0} { set top [lindex $argv 0] }

open_project -reset hls_arch_hls
set_top $top
add_files $repo/src/fpga/arch/arch_hls_top.cpp -cflags $cflags
add_files -tb $here/arch_hls_tb.cpp -cflags "$cflags -I$here/.."
open_solution -reset solution1
# The part and clock every hls/ project shares (hls/settings.tcl: set_part, create_clock), or the
# thesis's own when that file is absent.
set settings [file join $here .. settings.tcl]
if {[file exists $settings]} {
  source $settings
} else {
  set_part xc7z020clg484-1
  create_clock -period 10
}
csim_design
csynth_design
cosim_design
exit
