find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/**/*_test.cc goes into one binary; CTest sees each TEST separately.
file(GLOB_RECURSE AHCSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
# The step-allocation test replaces the global operator new; it gets a binary of its own so that
# every other test keeps the allocator (and AddressSanitizer's new/delete checks) as shipped.
set(AHCSIM_ALLOC_TEST_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/cosim/step_allocation_test.cc)
list(REMOVE_ITEM AHCSIM_TEST_SOURCES ${AHCSIM_ALLOC_TEST_SOURCE})
add_executable(ahcsim_tests ${AHCSIM_TEST_SOURCES})
target_link_libraries(ahcsim_tests PRIVATE ahcsim_app GTest::gtest GTest::gtest_main
                      PkgConfig::NETCDF)  # the Capytaine test writes its dataset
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
