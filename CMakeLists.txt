# The compiled kernel of r2op's planner: kinematics, constraints and projection (r2op.plan._kernel).
# Built by scikit-build-core with nanobind and Eigen (cmeel-eigen) when the package is installed.
cmake_minimum_required(VERSION 3.18...3.31)
project(r2op_kernel LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Python 3.11 COMPONENTS Interpreter Development.Module REQUIRED)
execute_process(
  COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
  OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT)
find_package(nanobind CONFIG REQUIRED)
execute_process(
  COMMAND "${Python_EXECUTABLE}" -m cmeel cmake
  OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE cmeel_prefix ERROR_QUIET)
find_path(EIGEN3_INCLUDE_DIR Eigen/Core HINTS "${cmeel_prefix}/include/eigen3" PATH_SUFFIXES eigen3
          REQUIRED)

nanobind_add_module(_kernel NB_STATIC kernel/module.cpp)
target_include_directories(_kernel PRIVATE "${EIGEN3_INCLUDE_DIR}" kernel)
target_compile_options(_kernel PRIVATE -O2 -Wall -Wextra)
install(TARGETS _kernel LIBRARY DESTINATION r2op/plan)
