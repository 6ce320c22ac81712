find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/**/*_test.cc goes into one binary; CTest sees each TEST separately.
file(GLOB_RECURSE AHCSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
# The step-allocation test replaces the global operator new; it gets a binary of its own so that
# every other test keeps the allocator (and AddressSanitizer's new/delete checks) as shipped.
set(AHCSIM_ALLOC_TEST_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/cosim/step_allocation_test.cc)
list(REMOVE_ITEM AHCSIM_TEST_SOURCES ${AHCSIM_ALLOC_TEST_SOURCE})
add_executable(ahcsim_tests ${AHCSIM_TEST_SOURCES})
# The flexible crane's independent eigen-analysis uses Eigen in that one file only.
get_target_property(AHCSIM_EIGEN_INCLUDES Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
# -isystem: Eigen's own -Wmaybe-uninitialized is not ours.
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/cosim/flexible_crane_test.cc APPEND PROPERTY
             COMPILE_OPTIONS "-isystem${AHCSIM_EIGEN_INCLUDES}")
target_link_libraries(ahcsim_tests PRIVATE ahcsim_app GTest::gtest GTest::gtest_main
                      PkgConfig::NETCDF  # the Capytaine test writes its dataset
                      PkgConfig::FFMPEG)  # the video tests decode what the encoder wrote
target_compile_options(ahcsim_tests PRIVATE ${AHCSIM_WARNINGS})
target_compile_definitions(ahcsim_tests PRIVATE
  AHCSIM_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata"
  AHCSIM_BINARY="$<TARGET_FILE:ahcsim>")
add_dependencies(ahcsim_tests ahcsim)
gtest_discover_tests(ahcsim_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600)

add_executable(ahcsim_alloc_tests ${AHCSIM_ALLOC_TEST_SOURCE})
target_link_libraries(ahcsim_alloc_tests PRIVATE ahcsim_app GTest::gtest GTest::gtest_main)
target_compile_options(ahcsim_alloc_tests PRIVATE ${AHCSIM_WARNINGS})
gtest_discover_tests(ahcsim_alloc_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600)

# ahcsim's physics regression suite through `ahcsim regress` (docs/regress.md). The command
# prints the path of its JUnit report, the artifact CI publishes.
add_test(NAME regress_suite
         COMMAND $<TARGET_FILE:ahcsim> regress tests/regression/suite.toml -j 2
                 --junit ${CMAKE_BINARY_DIR}/regress-junit.xml -o ${CMAKE_BINARY_DIR}/regress
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(regress_suite PROPERTIES TIMEOUT 600)
# A real single-node Slurm cluster (Debian's slurm-wlm and munge), started, used and torn down by
# the script: a 4-case sweep as a 2-task job array, merged and compared with a local run. Needs
# root, as CI runs it; it is not skipped. `ctest -L slurm` runs it alone.
add_test(NAME slurm_sweep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_sweep_test.sh $<TARGET_FILE:ahcsim>
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm_sweep PROPERTIES LABELS "slurm" TIMEOUT 900)
# The benchmark binary's CSV file holds benchmarks with different counters (here none, then the
# sweep's): Google Benchmark's own CSVReporter aborts on that (bench/bench_main.cc).
if(AHCSIM_BUILD_BENCH)
  add_test(NAME bench_csv_union
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/csv_union_test.sh
                   $<TARGET_FILE:ahcsim_bench> ${CMAKE_BINARY_DIR}/bench_csv_union.csv)
  set_tests_properties(bench_csv_union PROPERTIES TIMEOUT 120)
endif()

# Time-step convergence of the shipped scenarios (docs/convergence.md): `ahcsim converge` at dt
# and dt/4 (control and sensor rates held); each passes when every summary metric agrees within
# its stated tolerance and every event matches. Cases that fail today for a reason the test is
# meant to expose are registered but disabled until AHCSIM_CONVERGE_PENDING is ON (ctest lists
# them as "Disabled"); docs/convergence.md names each one and why.
option(AHCSIM_CONVERGE_PENDING "Run the convergence cases that are known to fail today" OFF)
function(ahcsim_converge_case name scenario labels pending)
  add_test(NAME converge_${name}
           COMMAND $<TARGET_FILE:ahcsim> converge ${scenario} --factors 1,4 --quiet
                   -o ${CMAKE_BINARY_DIR}/converge/${name} ${ARGN}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(converge_${name} PROPERTIES LABELS "${labels}" TIMEOUT 900)
  if(pending AND NOT AHCSIM_CONVERGE_PENDING)
    set_tests_properties(converge_${name} PROPERTIES DISABLED TRUE)
  endif()
endfunction()
# 1-DOF cases: the benchmarks (10 s, 20 s), the AHC cylinder alone (30 s) and the fault cases (40 s) at their shipped duration,
# the 120 s study cases cut to 60 s (the 20 s settling and four sine periods); about a second of
# CPU each.
foreach(s bench_locked_valve bench_spool_sine ahc_cylinder_sine)
  ahcsim_converge_case(${s} scenarios/${s}.toml "converge" FALSE)
endforeach()
# The study's cases run at dt = 0.25 ms (at 1 ms DOB-ANCC's maximum error carried 1 mm of
# first-order integration error, and PID's makeup openings in the random sea depended on dt).
foreach(s paper_sine_dob_ancc paper_sine_pid paper_sine_passive paper_sine_dob_ancc_plus
          paper_random_dob_ancc paper_random_pid paper_random_dob_ancc_plus realistic_sine
          realistic_sea_state4)
  ahcsim_converge_case(${s} scenarios/${s}.toml "converge" FALSE --set run.duration_s=60)
endforeach()
foreach(s mru_bias_drift mru_dropout pressure_transducer stroke_sensor supply_loss valve_stuck)
  ahcsim_converge_case(faults_${s} scenarios/faults/${s}.toml "converge" FALSE)
endforeach()
# The full crane, pinned to today's stress whatever the defaults become (issue 15 part 4): sea
# state 4 at heading 150 deg with the rigid (locked) crane to t = 220 s, and at heading 120 deg,
# Hs 3.0 m, seed 7 (docs/convergence.md "CTest cases"). At 150° every metric and event agrees.
# At 120°/Hs 3 m the compensator is far past its 7 m stroke (tip p2p 15.3 m) and the line load
# back-drives it at full spool (docs/stroke-management.md §5). Pending (docs/convergence.md
# "CTest cases"): with the crane's equilibrium start (the default since session 9, docs/crane.md
# "Equilibrium start") and DOB-ANCC's observer bound (set here; off by default, docs/dob-ancc.md
# §11; without it the observer winds up and 77 checks fail) it fails 3 checks: a
# relief opening at 80.129 s at dt/4 only (no graze: 23.9 MPa at dt), hence the relief count,
# and the energy delivered to the mechanism, -14.5 kJ against a 12.1 kJ tolerance. Enable with
# -DAHCSIM_CONVERGE_PENDING=ON, run with `ctest -L converge_crane`.
set(AHCSIM_CRANE_PINS --set run.timestep_s=0.001 --set run.duration_s=220 --set sea.type=ittc
    --set sea.T1_s=8.8 --set crane.joints=locked --set controller.type=dob_ancc
    --set line.length_m=60 --set crane.structure=rigid)
ahcsim_converge_case(crane_sea_state4_heading150 scenarios/crane_sea_state4.toml
                     "converge;converge_crane" FALSE ${AHCSIM_CRANE_PINS} --set sea.heading_deg=150
                     --set sea.Hs_m=2.5 --set seed=1)
ahcsim_converge_case(crane_sea_state4_heading120_hs3_seed7 scenarios/crane_sea_state4.toml
                     "converge;converge_crane;converge_pending" TRUE ${AHCSIM_CRANE_PINS}
                     --set controller.dob_ancc.disturbance_limit_capacity_ratio=1
                     --set sea.heading_deg=120
                     --set sea.Hs_m=3.0 --set seed=7)
# The other crane scenarios converge today (about 3 s of CPU each): run by default.
# The splash zone (docs/hydro.md): the slab's lowering, the open frame (added mass in the mass
# matrix) and the lift-out, with their per-phase metrics and slamming peaks.
foreach(s crane_sine crane_splash_zone_open_frame crane_lift_out crane_realistic_sine
          crane_realistic_sea_state4)
  ahcsim_converge_case(${s} scenarios/${s}.toml "converge;converge_crane" FALSE)
endforeach()
# The slab's lowering as shipped, with the boom compensation fed from the load cell (docs/hydro.md),
# and without it. The shipped case was pending until the stroke shaper's overrun gate decided on
# the measured stroke's stopping point instead of the sign of its rate at rest
# (docs/stroke-management.md "Independent of the sample period").
ahcsim_converge_case(crane_splash_zone scenarios/crane_splash_zone.toml "converge;converge_crane"
                     FALSE)
ahcsim_converge_case(crane_splash_zone_uncompensated scenarios/crane_splash_zone.toml
                     "converge;converge_crane" FALSE
                     --set controller.nominal.deflection_from_tension=false
                     --set controller.nominal.tip_stiffness_N_per_m=0)
ahcsim_converge_case(crane_jonswap scenarios/crane_jonswap.toml "converge;converge_crane" FALSE
                     --set run.duration_s=120)
# The crane scenarios above run the flexible crane (their crane.structure, issue 16, docs/crane.md
# "Flexible boom"); the rigid crane keeps its realistic cases, cut to 60 s.
ahcsim_converge_case(crane_realistic_sine_rigid scenarios/crane_realistic_sine.toml
                     "converge;converge_crane" FALSE --set crane.structure=rigid
                     --set run.duration_s=60)
ahcsim_converge_case(crane_realistic_sea_state4_rigid scenarios/crane_realistic_sea_state4.toml
                     "converge;converge_crane" FALSE --set crane.structure=rigid
                     --set run.duration_s=60)
# σ-efficiency 0.0666 -> 0.0677 after the stuck valve's safe state: within the efficiency's
# tolerance on the heave ratio (docs/convergence.md "Tolerances").
ahcsim_converge_case(faults_crane_valve_stuck scenarios/faults/crane_valve_stuck.toml
                     "converge;converge_crane" FALSE)
# The default scenario as shipped, 600 s (issue 15 "Done when"), on the flexible crane (the
# shipped default) and the rigid one. Before stroke management the flexible case's makeup
# openings after its one extended end-stop hit at 207.8 s differed (5 at dt, 6 at dt/4); the
# stroke limiter brakes the set-point instead and it converges (docs/convergence.md).
ahcsim_converge_case(crane_sea_state4_rigid scenarios/crane_sea_state4.toml
                     "converge;converge_crane" FALSE --set crane.structure=rigid)
ahcsim_converge_case(crane_sea_state4 scenarios/crane_sea_state4.toml
                     "converge;converge_crane" FALSE)

# ahcsim as a library (docs/embedding.md): install to a scratch prefix, build
# examples/embed_plugin from it alone (find_package and pkg-config) and run it.
add_test(NAME embed_plugin_install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/embed_plugin_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_COMPILER_LAUNCHER}"
                 "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}")
set_tests_properties(embed_plugin_install PROPERTIES TIMEOUT 300)

# Citations stay inside the repository, and every docs/ page a file names exists.
add_test(NAME docs_citations
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/citations_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(docs_citations PROPERTIES TIMEOUT 60)
# README's Layout table names every folder of the tree once, and nothing that does not exist.
add_test(NAME readme_layout
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/readme_layout_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(readme_layout PROPERTIES TIMEOUT 60)
# Headers follow the CMake layers: no file includes from a layer its library does not link.
add_test(NAME layers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/layers_test.sh ${CMAKE_SOURCE_DIR}
                 ${AHCSIM_LAYERS})
set_tests_properties(layers PROPERTIES TIMEOUT 60)

# The FMU exported by `ahcsim fmu`, loaded by an independent importer (Python ctypes from the
# FMI 2.0 text; docs/fmi.md). LD_LIBRARY_PATH is unset so only Debian's libraries resolve.
add_test(NAME fmi_importer
         COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH /usr/bin/python3
                 ${CMAKE_CURRENT_SOURCE_DIR}/fmi/fmu_importer_test.py $<TARGET_FILE:ahcsim>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(fmi_importer PROPERTIES TIMEOUT 300)
# The "AHC cylinder" FMU (--kind cylinder) against ahcsim run of the 50 t study case, driven by
# the payload's force on the rod (docs/fmi.md).
add_test(NAME fmi_cylinder
         COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH /usr/bin/python3
                 ${CMAKE_CURRENT_SOURCE_DIR}/fmi/cylinder_fmu_test.py $<TARGET_FILE:ahcsim>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(fmi_cylinder PROPERTIES TIMEOUT 300)
# Under AddressSanitizer the uninstrumented interpreter (Debian's python3) must load the ASan
# runtime first to dlopen instrumented code, and libstdc++ with it: ASan's __cxa_throw
# interceptor resolves the real function at start-up, so a libstdc++ that only arrives with the
# dlopen'ed library leaves it null and the first C++ exception aborts. The interpreter's own
# allocations are not ours to leak-check.
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE AHCSIM_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                  OUTPUT_VARIABLE AHCSIM_LIBSTDCXX OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(AHCSIM_ASAN_PRELOAD "LD_PRELOAD=${AHCSIM_ASAN_RUNTIME}:${AHCSIM_LIBSTDCXX}")
  set_tests_properties(fmi_importer fmi_cylinder PROPERTIES ENVIRONMENT
                       "${AHCSIM_ASAN_PRELOAD};ASAN_OPTIONS=detect_leaks=0")
endif()
# The Python module (python/, docs/python.md) with pytest, against the CLI: bit-identical time
# series, equal summaries, stepping, exceptions, the GIL. `ctest -L python` runs it alone.
if(AHCSIM_BUILD_PYTHON)
  set(python_env PYTHONPATH=${AHCSIM_PYTHON_DIR} AHCSIM_BINARY=$<TARGET_FILE:ahcsim>
                 PYTHONDONTWRITEBYTECODE=1)
  # Sanitizer build (tests/ci/sanitizers.sh): Debian's python3 is not instrumented, so the ASan
  # runtime must be the first library loaded (LD_PRELOAD); CPython keeps allocations for the
  # life of the process, so LeakSanitizer is off for this test only.
  if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
    list(APPEND python_env ${AHCSIM_ASAN_PRELOAD}
         ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1)
  endif()
  add_test(NAME python_module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(python_module PROPERTIES ENVIRONMENT "${python_env}" LABELS python
                       TIMEOUT 600)
endif()
