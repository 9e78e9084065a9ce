# Vitis HLS projects for the block-level architecture's IP cores (src/fpga/arch/arch_block_top.cpp,
# thesis figure 5.12): each kernel behind AXI-Stream ports plus the row-aware width converters,
# one project per IP core (C simulation once against the per-kernel designs, arch_block_tb.cpp;
# then synthesis, C/RTL co-simulation and export to the IP catalog, which is what Vivado's block
# design instantiates beside its own DMA, switch and broadcaster IP). Some IPs only:
#   vitis_hls -f run_hls.tcl -tclargs half_sample_ip depth2vertex_ip
# Part and clock from ../settings.tcl when present, else the thesis's Zynq-7020 at 100 MHz (10 ns).
# Run from anywhere: vitis_hls -f hls/arch_block/run_hls.tcl
set here [file dirname [info script]]
set repo [file normalize [file join $here .. ..]]
set cflags "-std=c++14 -I$repo/src -I$repo/include"
set tops {mm2m_sample_ip bilateral_filter_3x3_ip bilateral_filter_5x5_ip half_sample_ip depth2vertex_ip
          vertex2normal_ip dwc_unpack4_ip dwc_unpack2_ip dwc_pack4_ip}
if {[info exists argv] && [llength $argv] > 0} { set tops $argv }

set first 1
foreach top $tops {
  open_project -reset hls_arch_block_$top
  set_top $top
  add_files $repo/src/fpga/arch/arch_block_top.cpp -cflags $cflags
  add_files -tb $here/arch_block_tb.cpp -cflags "$cflags -I$here/.."
  open_solution -reset solution1
  # The part and clock every hls/ project shares (hls/settings.tcl: set_part, create_clock), or
  # the thesis's own when that file is absent.
  set settings [file join $here .. settings.tcl]
  if {[file exists $settings]} {
    source $settings
  } else {
    set_part xc7z020clg484-1
    create_clock -period 10
  }
  if {$first} { csim_design }
  set first 0
  csynth_design
  cosim_design
  export_design -format ip_catalog
  close_project
}
exit
