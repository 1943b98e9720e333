# SPDX-License-Identifier: MIT
# What the build spends its time on.
#
# hullwave_driver_optimization(target): a program that drives the libraries (a test program, the
# command-line front end) is compiled at -O1. Its own code parses options and checks results; the
# physics it runs lives in the libraries, which keep the build type's optimisation. Header-only
# option parsing (CLI11) and GoogleTest cost most of these files' compile time at -O2/-O3 and buy
# nothing at run time. HULLWAVE_OPTIMIZE_DRIVERS=ON compiles them like the libraries.
option(HULLWAVE_OPTIMIZE_DRIVERS "Compile test programs and the CLI front end at the build type's optimisation (default: -O1)" OFF)
function(hullwave_driver_optimization target)
  if(NOT HULLWAVE_OPTIMIZE_DRIVERS)
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
  endif()
endfunction()

# A sanitizer build keeps line tables for its stack traces, not full debug information, which costs
# about a sixth of its compile time on this code (Eigen's decompositions above all).
if(HULLWAVE_SANITIZE)
  add_compile_options($<$<CXX_COMPILER_ID:Clang>:-gline-tables-only> $<$<CXX_COMPILER_ID:GNU>:-g1>)
endif()
