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

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports false -Wrestrict positives inside std::string at -O3 (GCC bug 105329).
  add_compile_options(-Wno-restrict)
endif()
if(FLOWCAVE_NATIVE)
  add_compile_options(-march=native)
endif()
if(FLOWCAVE_SANITIZE)
  # -fno-sanitize-recover: undefined behaviour ends the program, so a test that hits it fails.
  # float-cast-overflow is not part of "undefined" in GCC: a float too large for its int is UB too.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

add_subdirectory(core)
add_subdirectory(config)
add_subdirectory(gpu)
add_subdirectory(shaders)
add_subdirectory(renderer)
add_subdirectory(master)

if(FLOWCAVE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
