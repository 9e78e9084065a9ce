# Vitis HLS project for mm2m_sample: C simulation, synthesis and C/RTL co-simulation of mm2m_sample_top
# (src/kernels/mm2m_sample/mm2m_sample_top.cpp) for the target of hls/settings.tcl.
# Run from anywhere: vitis_hls -f hls/mm2m_sample/run_hls.tcl (project: hls/mm2m_sample/hls_mm2m_sample/)
source [file join [file dirname [info script]] .. settings.tcl]
hf_run_hls mm2m_sample mm2m_sample_top {src/kernels/mm2m_sample/mm2m_sample_top.cpp} {mm2m_sample_tb.cpp}
exit
