cmake_minimum_required(VERSION 3.25)
project(swesph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SWESPH_WERROR "Treat warnings as errors (CI)" OFF)
option(SWESPH_BUILD_TESTS "Build the test suite" ON)
option(SWESPH_WITH_TRANSPORT "Build the transport module (modules/transport): pollutants and suspended sediment" ON)
option(SWESPH_FUZZ "Build the case-parser fuzz target (clang, libFuzzer; tools/fuzz_case_parser.sh)" OFF)
option(SWESPH_OPENMP "Share the particle loops among threads (OpenMP); results do not depend on the thread count" ON)
option(SWESPH_NATIVE "Compile for this machine's vector units (-march=native): the pair sums run 8 particles at a time
  with AVX-512; the answers are the same to the bit either way" ON)

# The pair sums are written so the compiler can run them in vector lanes (physics/momentum_equation.cpp): their
# selects need -fno-trapping-math (nothing here traps on floating-point exceptions), a square root in a lane needs
# -fno-math-errno (nothing reads errno after arithmetic; the values are unchanged), and with fused multiply-adds
# barred every build, native or not, rounds the same operations the same way.
add_compile_options(-fno-trapping-math -fno-math-errno -ffp-contract=off)
set(SWESPH_VECTOR_OPTIONS "")
if(SWESPH_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag("-march=native -mprefer-vector-width=512" SWESPH_HAS_MARCH_NATIVE)
  if(SWESPH_HAS_MARCH_NATIVE)
    set(SWESPH_VECTOR_OPTIONS -march=native -mprefer-vector-width=512)  # src/CMakeLists.txt: the pair sums' files
  endif()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(netCDF REQUIRED CONFIG)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Odeint
find_package(PROJ 9 REQUIRED CONFIG)  # centreline CRS: WKT, grid mapping, lon/lat
if(SWESPH_OPENMP)
  find_package(OpenMP REQUIRED)  # GCC's libgomp
endif()

add_library(swesph_warnings INTERFACE)
target_compile_options(swesph_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<BOOL:${SWESPH_WERROR}>:-Werror>)

if(SWESPH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

add_subdirectory(src)
if(SWESPH_WITH_TRANSPORT)
  add_subdirectory(modules/transport)
  target_link_libraries(swesph PRIVATE swesph_transport)
endif()

if(SWESPH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SWESPH_FUZZ)
  add_subdirectory(fuzz)
endif()

# Kernel micro-benchmarks (Google Benchmark): built always, timed only on demand.
add_subdirectory(bench)
