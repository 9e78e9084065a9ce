# The synthesis target, in one place: the part, the clock and which Vitis steps run. Every
# hls/*/run_hls.tcl sources this file; the designs' maximum sizes are the other half of the
# target and live in src/hw/hw_limits.hpp (its defaults fit this part: 320x240 frames, the 41-row
# track scratchpad, 256^3 volumes; the sources are compiled with no -D, so those defaults hold).
#
# How a run_hls.tcl uses it (a kernel's or a multi-kernel architecture's, e.g. hls/arch_hybrid/):
#
#   source [file join [file dirname [info script]] .. settings.tcl]
#   hf_run_hls <name> <top function> {<source .cpp relative to the repo> ...} {<testbench .cpp> ...}
#
# hf_run_hls creates the Vitis project hls/<name>/hls_<name>/ beside the script (git-ignored:
# .gitignore's hls/*/hls_*/), adds the sources with $hf_cflags and the testbenches, sets the part
# and the clock and runs $hf_steps. Paths of testbenches are relative to the script's folder.
# To override from the shell: HF_HLS_PART, HF_HLS_CLOCK_NS, HF_HLS_STEPS (e.g. "csim csynth").

# xc7z020clg484-1: the thesis's Zynq-7020 (ZC702 / ZedBoard class), 100 MHz.
set hf_part xc7z020clg484-1
set hf_clock_ns 10
set hf_steps {csim csynth cosim}
if {[info exists ::env(HF_HLS_PART)]} { set hf_part $::env(HF_HLS_PART) }
if {[info exists ::env(HF_HLS_CLOCK_NS)]} { set hf_clock_ns $::env(HF_HLS_CLOCK_NS) }
if {[info exists ::env(HF_HLS_STEPS)]} { set hf_steps $::env(HF_HLS_STEPS) }

set hf_repo [file normalize [file join [file dirname [info script]] ..]]
# Vitis takes C++11/14 (scripts/check_cxx14.sh checks every source compiles so).
set hf_cflags "-std=c++14 -I$hf_repo/src -I$hf_repo/include"

proc hf_run_hls {name top sources testbenches} {
  global hf_part hf_clock_ns hf_steps hf_repo hf_cflags
  # The project folder goes beside the calling script, wherever vitis_hls was started.
  set here [file normalize [file dirname [info script]]]
  cd $here
  open_project -reset hls_$name
  set_top $top
  foreach s $sources { add_files [file join $hf_repo $s] -cflags $hf_cflags }
  foreach t $testbenches { add_files -tb [file join $here $t] -cflags $hf_cflags }
  open_solution -reset solution1
  set_part $hf_part
  create_clock -period $hf_clock_ns
  foreach step $hf_steps {
    switch -- $step {
      csim { csim_design }
      csynth { csynth_design }
      cosim { cosim_design }
      export { export_design -format ip_catalog }
      default { error "hls/settings.tcl: unknown step '$step' (csim, csynth, cosim, export)" }
    }
  }
}
