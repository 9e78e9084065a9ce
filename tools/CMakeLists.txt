# Developer tools that generate checked-in sources.

# fit_bilateral_exp: fits the bilateral filter's piecewise-linear range weight to real frames and
# writes src/hw/bilateral_exp_pwl.hpp (see the tool's header comment).
add_executable(fit_bilateral_exp fit_bilateral_exp.cpp)
target_link_libraries(fit_bilateral_exp PRIVATE hf_kernels hf_io)
# A developer tool of the kernels' own design (it reads bilateral_filter_math.hpp and io/): src/
# privately, as the libraries see it.
target_include_directories(fit_bilateral_exp PRIVATE ${PROJECT_SOURCE_DIR}/src)
