cmake_minimum_required(VERSION 3.25)
project(flowcave LANGUAGES CXX VERSION 0.1.0)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FLOWCAVE_BUILD_TESTS "Build the test suite" ON)
option(FLOWCAVE_NATIVE "Tune for the build machine's CPU (-march=native)" OFF)
option(FLOWCAVE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (any report is fatal)" OFF)

find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(pugixml REQUIRED)
find_package(ZLIB REQUIRED)

# The CUDA backend (gpu/cuda/) is built wherever nvcc is found: on the PATH, or in the toolkit's
# usual folder. Its architectures are set before CMake probes nvcc: CMake 3.25's own default
# (sm_52) is one CUDA 13 no longer compiles for.
include(CheckLanguage)
if(NOT CMAKE_CUDA_COMPILER AND NOT DEFINED ENV{CUDACXX})
  find_program(FLOWCAVE_NVCC nvcc HINTS ENV CUDA_HOME PATHS /usr/local/cuda PATH_SUFFIXES bin)
  if(FLOWCAVE_NVCC)
    set(CMAKE_CUDA_COMPILER ${FLOWCAVE_NVCC})
  endif()
endif()
if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
  set(CMAKE_CUDA_ARCHITECTURES "80-real;90")  # A100 and H100 code, and PTX for later GPUs
endif()
check_language(CUDA)
set(flowcave_cuda_default OFF)
if(CMAKE_CUDA_COMPILER)
  set(flowcave_cuda_default ON)
endif()
option(FLOWCAVE_CUDA "Build the CUDA backend (gpu/cuda/); on by default where nvcc is found" ${flowcave_cuda_default})
if(FLOWCAVE_CUDA)
  enable_language(CUDA)
  find_package(CUDAToolkit REQUIRED)
  # CUDA sources take the C++ standard (20), whose nvcc flag CMake 3.25 does not know yet.
  set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION "-std=c++20")
  set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION "-std=c++20")
endif()

# The warning, tuning and sanitizer flags are the host compiler's: nvcc has its own (gpu/CMakeLists.txt).
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra> $<$<COMPILE_LANGUAGE:CXX>:-Wpedantic>)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports false -Wrestrict positives inside std::string at -O3 (GCC bug 105329).
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-restrict>)
endif()
if(FLOWCAVE_NATIVE)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-march=native>)
endif()
if(FLOWCAVE_SANITIZE)
  # -fno-sanitize-recover: undefined behaviour ends the program, so a test that hits it fails.
  # float-cast-overflow is not part of "undefined" in GCC: a float too large for its int is UB too.
  add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:-fsanitize=address,undefined,float-cast-overflow;-fno-sanitize-recover=all;-fno-omit-frame-pointer>")
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

add_subdirectory(core)
add_subdirectory(config)
add_subdirectory(gpu)
add_subdirectory(shaders)
add_subdirectory(renderer)
add_subdirectory(console)
add_subdirectory(master)
add_subdirectory(bench)

if(FLOWCAVE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
