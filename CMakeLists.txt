cmake_minimum_required(VERSION 3.22)
project(palpate VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PALPATE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PALPATE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(PALPATE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The libFuzzer targets of tests/fuzz share the sanitizer build: every
# library is compiled with libFuzzer's coverage instrumentation
# (-fsanitize=fuzzer-no-link, which the sanitizer runtime satisfies in the
# ordinary test executables) and only the fuzz targets link libFuzzer.
option(PALPATE_FUZZ "Build the libFuzzer targets (needs clang and PALPATE_SANITIZE)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # Paths under the source tree are hashed relative to it, so that another
  # clone (CI's, say) reuses what this one compiled.
  set(CMAKE_CXX_COMPILER_LAUNCHER
      "${CMAKE_COMMAND};-E;env;CCACHE_BASEDIR=${CMAKE_SOURCE_DIR};CCACHE_NOHASHDIR=1;${CCACHE_PROGRAM}")
endif()

add_compile_options(-Wall -Wextra)
if(PALPATE_SANITIZE)
  # GCC 12's -Wmaybe-uninitialized gives false positives in CGAL and the
  # standard library once the sanitizers instrument the code (clang has no
  # such warning).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -g1 -fno-sanitize-recover=undefined
                      $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  # Under __SANITIZE_ADDRESS__ Eigen stops trusting malloc's 16-byte
  # alignment and frees through its own aligned allocator, while Debian's
  # prebuilt PCL allocates clouds with plain malloc: freeing a PCL cloud from
  # our code then reads out of bounds. Keep Eigen on malloc, as PCL is.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PALPATE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT PALPATE_SANITIZE)
    message(FATAL_ERROR "PALPATE_FUZZ needs clang (CXX=clang++) and PALPATE_SANITIZE=ON")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Every dependency is a Debian package installed by scripts/bootstrap.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(CGAL REQUIRED)
# Sweeps across machines (palpate sweep --mpi); Debian's VTK (pulled in by
# PCL's io component) also links MPI::MPI_C without finding it.
find_package(MPI REQUIRED COMPONENTS C)
find_package(PCL 1.10 REQUIRED COMPONENTS common io kdtree search sample_consensus segmentation
             features filters surface)
find_package(octomap REQUIRED)
find_package(Threads REQUIRED)
# Simulation (sim/): Bullet in double precision and urdfdom.
find_package(Bullet REQUIRED CONFIG CONFIGS BulletConfig-float64.cmake
             PATHS /usr/lib/x86_64-linux-gnu/cmake/bullet NO_DEFAULT_PATH)
find_package(urdfdom REQUIRED)
# The viewer's page carries three.js and its OrbitControls (Debian's libjs-three, r111).
find_file(PALPATE_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
find_file(PALPATE_ORBIT_CONTROLS_JS OrbitControls.js PATHS /usr/share/javascript/three/examples/js/controls
          NO_DEFAULT_PATH)
if(NOT PALPATE_THREE_JS OR NOT PALPATE_ORBIT_CONTROLS_JS)
  message(FATAL_ERROR "three.js not found: install libjs-three (scripts/bootstrap does)")
endif()

set(PALPATE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(reconstruct)
add_subdirectory(evaluate)
add_subdirectory(objects)
add_subdirectory(experiment)
add_subdirectory(cli)

if(PALPATE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(PALPATE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
