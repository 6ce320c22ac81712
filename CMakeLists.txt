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
# The layer libraries also go into shared objects (the Python module, python/).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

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
# The report PNGs (charts, heat maps) are drawn on the CPU (src/render/raster.h): FreeType
# renders their text in DejaVu Sans (fonts-dejavu-core), so plots never load OpenGL.
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
find_package(ZLIB REQUIRED)  # deflate of the PNG rows (src/render/png_writer.cc)
find_file(AHCSIM_FONT_FILE DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu REQUIRED
          NO_DEFAULT_PATH)
pkg_check_modules(YAMLCPP REQUIRED IMPORTED_TARGET yaml-cpp)  # OrcaFlex vessel types (RAOs)
find_package(Eigen3 REQUIRED NO_MODULE)  # RAOs solved from hydrodynamic coefficients
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)  # Capytaine datasets
# FMU export (ahcsim fmu): the archive and modelDescription.xml.
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)

set(AHCSIM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# One static library per layer (docs/architecture.md §2), each linking only the layers below it.
# A layer's sources are every .cc under its folders. AHCSIM_LAYERS records name, folders and
# links for the include check (tests/docs/layers_test.sh).
set(AHCSIM_LAYER_TARGETS)
set(AHCSIM_LAYERS)
function(ahcsim_layer name)
  cmake_parse_arguments(LAYER "" "" "DIRS;LINKS" ${ARGN})
  set(sources)
  foreach(dir ${LAYER_DIRS})
    file(GLOB_RECURSE dir_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*.cc)
    list(APPEND sources ${dir_sources})
  endforeach()
  list(FILTER sources EXCLUDE REGEX "/src/app/main\\.cc$|/src/fmi/fmi2_functions\\.cc$")
  add_library(${name} STATIC ${sources})
  # Position-independent, so a user's shared library, the FMU (src/fmi) or a Python module can
  # link the layers.
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(${name} PUBLIC ${LAYER_LINKS})
  target_compile_options(${name} PRIVATE ${AHCSIM_WARNINGS})
  set(layer_links ${LAYER_LINKS})
  list(FILTER layer_links INCLUDE REGEX "^ahcsim_")
  string(REPLACE ";" "," dirs "${LAYER_DIRS}")
  string(REPLACE ";" "," links "${layer_links}")
  set(AHCSIM_LAYER_TARGETS ${AHCSIM_LAYER_TARGETS} ${name} PARENT_SCOPE)
  set(AHCSIM_LAYERS ${AHCSIM_LAYERS} "${name}=${dirs}=${links}" PARENT_SCOPE)
endfunction()

# 0 base: files, CSV, numbers, suggestions, error types.
ahcsim_layer(ahcsim_base DIRS src/io src/config LINKS Threads::Threads)
target_include_directories(ahcsim_base PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>
                           $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>)
target_compile_definitions(ahcsim_base PUBLIC $<BUILD_INTERFACE:AHCSIM_VERSION="${PROJECT_VERSION}">
                           $<BUILD_INTERFACE:AHCSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}">)
# 1 model: one concept each, no co-simulation.
ahcsim_layer(ahcsim_model
             DIRS src/plugin src/scenario src/sea src/vessel src/hydro src/sensors src/control
             LINKS ahcsim_base mujoco::mujoco PkgConfig::TOMLPP)
# The RAO importers (src/vessel/): OrcaFlex YAML, the 6-DOF frequency-domain solve, Capytaine.
target_link_libraries(ahcsim_model PRIVATE PkgConfig::YAMLCPP Eigen3::Eigen PkgConfig::NETCDF)
# 2 the hydraulic-actuator plugin (plant physics and controllers), the co-simulation loop with
# its metrics, and the studies (sweeps, regression suites) as data.
ahcsim_layer(ahcsim_hydraulic DIRS plugins/hydraulic LINKS ahcsim_model)
ahcsim_layer(ahcsim_cosim DIRS src/cosim src/metrics LINKS ahcsim_model)
ahcsim_layer(ahcsim_studies DIRS src/sweep src/regress src/converge LINKS ahcsim_model)
# 3 the offscreen renderer: scene, stills, MP4 video and plots. lodepng is public so tests can
# decode what the renderer writes. FFmpeg's headers only: src/render/ffmpeg_api.cc opens its
# libraries on the first video, so other commands never map them (~130 shared libraries).
ahcsim_layer(ahcsim_render DIRS src/render LINKS ahcsim_cosim ${LODEPNG_LIBRARY})
target_include_directories(ahcsim_render PUBLIC ${LODEPNG_INCLUDE_DIR})
target_include_directories(ahcsim_render PRIVATE ${FFMPEG_INCLUDE_DIRS})
# OSMesa's header only: src/render/gl_context.cc opens the library on the first GL context, so
# a run without video or plots never loads libLLVM (docs/performance.md, "Start-up and memory").
target_include_directories(ahcsim_render PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(ahcsim_render PRIVATE PkgConfig::FREETYPE ZLIB::ZLIB)
target_compile_definitions(ahcsim_render PRIVATE AHCSIM_FONT_PATH="${AHCSIM_FONT_FILE}")
target_link_libraries(ahcsim_render PRIVATE ${CMAKE_DL_LIBS})
# 4 the application: everything the CLI does, so tests can call it in-process.
ahcsim_layer(ahcsim_app DIRS src/app LINKS ahcsim_hydraulic ahcsim_render ahcsim_studies)
target_link_libraries(ahcsim_app PRIVATE PkgConfig::LIBZIP PkgConfig::LIBXML2)
# 5 the FMI 2.0 co-simulation runtime (docs/fmi.md): FmuInstance in a static layer library, and
# the FMU's shared library, which exports the fmi2* functions and nothing else.
ahcsim_layer(ahcsim_fmi DIRS src/fmi LINKS ahcsim_app)
add_library(ahcsim_fmu SHARED src/fmi/fmi2_functions.cc)
target_link_libraries(ahcsim_fmu PRIVATE ahcsim_fmi)
target_compile_options(ahcsim_fmu PRIVATE ${AHCSIM_WARNINGS})
set_target_properties(ahcsim_fmu PROPERTIES CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON LINK_DEPENDS
                      ${CMAKE_SOURCE_DIR}/src/fmi/fmi2_exports.map)
target_link_options(ahcsim_fmu PRIVATE
                    -Wl,--version-script=${CMAKE_SOURCE_DIR}/src/fmi/fmi2_exports.map
                    -Wl,--no-undefined -Wl,--as-needed)
# A sanitizer build (tests/ci/sanitizers.sh) links the sanitizer runtimes into the library too.
string(REGEX MATCHALL "-fsanitize=[^ ]+" AHCSIM_SANITIZE_FLAGS "${CMAKE_CXX_FLAGS}")
target_link_options(ahcsim_fmu PRIVATE ${AHCSIM_SANITIZE_FLAGS})

add_executable(ahcsim src/app/main.cc)
target_link_libraries(ahcsim PRIVATE ahcsim_app)
target_compile_options(ahcsim PRIVATE ${AHCSIM_WARNINGS})
add_dependencies(ahcsim ahcsim_fmu)  # ahcsim fmu packs build/lib/libahcsim_fmu.so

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

# `cmake --install build --prefix P`: the layers up to the loop as a CMake package and a pkg-config
# file (cmake/install.cmake, docs/embedding.md), and the command.
include(cmake/install.cmake)

# The Python module `ahcsim` (python/, docs/python.md): pybind11 from Debian's pybind11-dev, for
# Debian's /usr/bin/python3. On by default when pybind11 and the interpreter are found.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, with its numpy and pybind11
endif()
find_package(Python3 3.9 QUIET COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
endif()
if(pybind11_FOUND)
  set(AHCSIM_PYTHON_DEFAULT ON)
else()
  set(AHCSIM_PYTHON_DEFAULT OFF)
endif()
option(AHCSIM_BUILD_PYTHON "Build the ahcsim Python module (needs pybind11-dev, python3-dev)"
       ${AHCSIM_PYTHON_DEFAULT})
if(AHCSIM_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "AHCSIM_BUILD_PYTHON needs pybind11 (Debian: pybind11-dev python3-dev)")
  endif()
  add_subdirectory(python)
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
  foreach(lib ${AHCSIM_LAYER_TARGETS})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  foreach(target scenario_fuzz plugin_config_fuzz)
    add_executable(${target} ${CMAKE_SOURCE_DIR}/fuzz/${target}.cc)
    target_link_libraries(${target} PRIVATE ahcsim_app)
    target_compile_options(${target} PRIVATE ${AHCSIM_WARNINGS} -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
