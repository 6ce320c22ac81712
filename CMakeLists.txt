cmake_minimum_required(VERSION 3.22)
project(ahcsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Debian's mujocoConfig.cmake lists /usr/include/libqhull_r (from libqhull-dev) as an include
# path although no public header needs it; locate the library directly instead.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(mujoco::mujoco UNKNOWN IMPORTED)
set_target_properties(mujoco::mujoco PROPERTIES IMPORTED_LOCATION ${MUJOCO_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${MUJOCO_INCLUDE_DIR})
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
# Offscreen rendering (src/render/): OSMesa (llvmpipe), FFmpeg for MP4, lodepng for PNG.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
find_path(LODEPNG_INCLUDE_DIR lodepng.h REQUIRED)
find_library(LODEPNG_LIBRARY lodepng REQUIRED)
pkg_check_modules(YAMLCPP REQUIRED IMPORTED_TARGET yaml-cpp)  # OrcaFlex vessel types (RAOs)
find_package(Eigen3 REQUIRED NO_MODULE)  # RAOs solved from hydrodynamic coefficients
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)  # Capytaine datasets

set(AHCSIM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# Core library: registry, scenario, sea, vessel, sensors, cosim, metrics, io.
file(GLOB_RECURSE AHCSIM_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/src/*.cc)
list(FILTER AHCSIM_CORE_SOURCES EXCLUDE REGEX "/src/(app|render)/")
add_library(ahcsim_core STATIC ${AHCSIM_CORE_SOURCES})
target_include_directories(ahcsim_core PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR})
target_link_libraries(ahcsim_core PUBLIC mujoco::mujoco PkgConfig::TOMLPP Threads::Threads
                      PRIVATE PkgConfig::YAMLCPP Eigen3::Eigen PkgConfig::NETCDF)
target_compile_options(ahcsim_core PRIVATE ${AHCSIM_WARNINGS})
target_compile_definitions(ahcsim_core PUBLIC AHCSIM_VERSION="${PROJECT_VERSION}"
                           AHCSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Hydraulic-actuator plugin: plant physics and controllers.
file(GLOB_RECURSE AHCSIM_HYDRAULIC_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/plugins/hydraulic/*.cc)
add_library(ahcsim_hydraulic STATIC ${AHCSIM_HYDRAULIC_SOURCES})
target_link_libraries(ahcsim_hydraulic PUBLIC ahcsim_core)
target_compile_options(ahcsim_hydraulic PRIVATE ${AHCSIM_WARNINGS})

# Offscreen renderer: scene, stills, MP4 video and plots (depends on the core, never the reverse).
file(GLOB AHCSIM_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/render/*.cc)
add_library(ahcsim_render STATIC ${AHCSIM_RENDER_SOURCES})
# FFmpeg and lodepng are public so tests can decode what the renderer writes.
target_include_directories(ahcsim_render PUBLIC ${LODEPNG_INCLUDE_DIR})
target_link_libraries(ahcsim_render PUBLIC ahcsim_core PkgConfig::FFMPEG ${LODEPNG_LIBRARY}
                      PRIVATE PkgConfig::OSMESA)
target_compile_options(ahcsim_render PRIVATE ${AHCSIM_WARNINGS})

# Application library (everything the CLI does, so tests can call it in-process).
file(GLOB AHCSIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/*.cc)
list(FILTER AHCSIM_APP_SOURCES EXCLUDE REGEX "/main\\.cc$")
add_library(ahcsim_app STATIC ${AHCSIM_APP_SOURCES})
target_link_libraries(ahcsim_app PUBLIC ahcsim_hydraulic ahcsim_render)
target_compile_options(ahcsim_app PRIVATE ${AHCSIM_WARNINGS})

add_executable(ahcsim src/app/main.cc)
target_link_libraries(ahcsim PRIVATE ahcsim_app)
target_compile_options(ahcsim PRIVATE ${AHCSIM_WARNINGS})

# Benchmarks (Google Benchmark): every bench/*.cc, one binary; built by default, run by hand
# (bench/README.md). bench/bench_main.cc is main() (Google Benchmark's, with a CSV file reporter
# that takes the union of the counters); the other bench files only register benchmarks.
option(AHCSIM_BUILD_BENCH "Build the benchmarks" ON)
if(AHCSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB AHCSIM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cc)
  add_executable(ahcsim_bench ${AHCSIM_BENCH_SOURCES})
  target_link_libraries(ahcsim_bench PRIVATE ahcsim_app benchmark::benchmark)
  target_compile_options(ahcsim_bench PRIVATE ${AHCSIM_WARNINGS})
endif()

option(AHCSIM_BUILD_TESTS "Build the test suite" ON)
if(AHCSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# libFuzzer targets (fuzz/, tests/ci/fuzz.sh): clang only. Every target is compiled with
# -fsanitize=fuzzer-no-link for coverage; the fuzz executables link libFuzzer's main. Add the
# sanitizers through CMAKE_CXX_FLAGS (the script uses address,undefined).
option(AHCSIM_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(AHCSIM_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AHCSIM_BUILD_FUZZ needs clang (libFuzzer); configure with "
                        "-DCMAKE_CXX_COMPILER=clang++")
  endif()
  foreach(lib ahcsim_core ahcsim_hydraulic ahcsim_render ahcsim_app)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  foreach(target scenario_fuzz plugin_config_fuzz)
    add_executable(${target} ${CMAKE_SOURCE_DIR}/fuzz/${target}.cc)
    target_link_libraries(${target} PRIVATE ahcsim_app)
    target_compile_options(${target} PRIVATE ${AHCSIM_WARNINGS} -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
