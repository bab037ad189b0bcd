cmake_minimum_required(VERSION 3.22)
project(scoretrack VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SCORETRACK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SCORETRACK_BUILD_TESTS "Build the unit and end-to-end tests" ON)
option(SCORETRACK_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(SCORETRACK_PYTHON "Build the Python extension module (python/)" OFF)
option(SCORETRACK_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)

find_package(simdjson REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# The reference trackers compute distances in float32 numpy arithmetic; fused
# multiply-add would change the last bit and with it gate decisions.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(SCORETRACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every module is a folder; new files are picked up without editing this file.
file(GLOB_RECURSE SCORETRACK_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
add_library(scoretrack_lib STATIC ${SCORETRACK_SOURCES})
target_include_directories(scoretrack_lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
if(SCORETRACK_PYTHON)
  # Linked into a shared extension module. (-ffp-contract=off keeps the arithmetic the same.)
  set_target_properties(scoretrack_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
target_link_libraries(scoretrack_lib PUBLIC simdjson::simdjson nlohmann_json::nlohmann_json
                      spdlog::spdlog Eigen3::Eigen Threads::Threads)

file(GLOB SCORETRACK_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/*.cpp)
add_executable(scoretrack ${SCORETRACK_APP_SOURCES})
target_link_libraries(scoretrack PRIVATE scoretrack_lib CLI11::CLI11)

if(SCORETRACK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # One test binary per module keeps rebuilds local to the module being changed.
  file(GLOB SCORETRACK_TEST_MODULES LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/tests/*)
  foreach(module_dir ${SCORETRACK_TEST_MODULES})
    if(IS_DIRECTORY ${module_dir})
      get_filename_component(module ${module_dir} NAME)
      file(GLOB module_tests CONFIGURE_DEPENDS ${module_dir}/*.cpp)
      if(module_tests)
        add_executable(test_${module} ${module_tests})
        target_link_libraries(test_${module} PRIVATE scoretrack_lib GTest::gtest GTest::gtest_main)
        target_compile_definitions(test_${module} PRIVATE
          SCORETRACK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
          SCORETRACK_BINARY="$<TARGET_FILE:scoretrack>")
        add_dependencies(test_${module} scoretrack)
        gtest_discover_tests(test_${module} WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60)
      endif()
    endif()
  endforeach()
endif()

if(SCORETRACK_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB SCORETRACK_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
    foreach(bench_src ${SCORETRACK_BENCH_SOURCES})
      get_filename_component(bench_name ${bench_src} NAME_WE)
      add_executable(${bench_name} ${bench_src})
      target_link_libraries(${bench_name} PRIVATE scoretrack_lib benchmark::benchmark)
    endforeach()
  endif()
endif()

if(SCORETRACK_PYTHON)
  add_subdirectory(python)
endif()

if(SCORETRACK_FUZZ)
  add_subdirectory(fuzz)
endif()
