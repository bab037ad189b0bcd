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
# The library and the CLI compiled as a few combined sources (CMake unity build): the heavy headers
# (nlohmann-json, spdlog/fmt, simdjson, Eigen, CLI11) are parsed and their templates instantiated once per
# batch instead of once per file; the first build takes about half the CPU time. OFF rebuilds single files
# while editing.
option(SCORETRACK_UNITY_BUILD "Compile the library and the CLI in combined batches (faster first build)" ON)
set(SCORETRACK_UNITY_BATCH_SIZE 16 CACHE STRING "Sources per combined batch of the library (SCORETRACK_UNITY_BUILD)")

find_package(simdjson REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
# NLopt's derivative-free optimisers (tune --search bobyqa|neldermead|sbplx), Debian's libnlopt-cxx-dev.
# Found by file: its two CMake packages (nlopt, nlopt_cxx) share one name.
find_path(NLOPT_INCLUDE_DIR nlopt.hpp REQUIRED)
find_library(NLOPT_CXX_LIBRARY nlopt_cxx REQUIRED)

# The reference trackers compute distances in float32 numpy arithmetic; fused
# multiply-add would change the last bit and with it gate decisions.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(SCORETRACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every module is a folder; new files are picked up without editing this file.
file(GLOB_RECURSE SCORETRACK_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
# Every configs/*.json, embedded: presets are taken by name from any folder (core/presets.hpp).
file(GLOB SCORETRACK_PRESET_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/configs/*.json)
set(SCORETRACK_PRESETS_CPP ${CMAKE_BINARY_DIR}/generated/embedded_presets.cpp)
add_custom_command(
  OUTPUT ${SCORETRACK_PRESETS_CPP}
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_SOURCE_DIR}/configs -DOUT=${SCORETRACK_PRESETS_CPP}
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_presets.cmake
  DEPENDS ${SCORETRACK_PRESET_FILES} ${CMAKE_SOURCE_DIR}/cmake/embed_presets.cmake
  COMMENT "Embedding configs/*.json")
# The version, commit and build type of --version, refreshed at every build.
set(SCORETRACK_VERSION_CPP ${CMAKE_BINARY_DIR}/generated/version_info.cpp)
set(SCORETRACK_DEPENDENCY_VERSIONS "simdjson ${simdjson_VERSION}, nlohmann-json ${nlohmann_json_VERSION}, \
spdlog ${spdlog_VERSION}, Eigen ${Eigen3_VERSION}")
add_custom_target(scoretrack_version_info
  BYPRODUCTS ${SCORETRACK_VERSION_CPP}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${SCORETRACK_VERSION_CPP}
          -DVERSION=${PROJECT_VERSION} "-DBUILD_TYPE=${CMAKE_BUILD_TYPE}"
          "-DDEPENDENCIES=${SCORETRACK_DEPENDENCY_VERSIONS}" -P ${CMAKE_SOURCE_DIR}/cmake/version_info.cmake
  COMMENT "Recording the version and commit")
add_library(scoretrack_lib STATIC ${SCORETRACK_SOURCES} ${SCORETRACK_PRESETS_CPP} ${SCORETRACK_VERSION_CPP})
add_dependencies(scoretrack_lib scoretrack_version_info)
# The version file is rewritten at every build: on its own, it does not recompile a batch.
set_source_files_properties(${SCORETRACK_VERSION_CPP} ${SCORETRACK_PRESETS_CPP} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
set_target_properties(scoretrack_lib PROPERTIES UNITY_BUILD ${SCORETRACK_UNITY_BUILD}
                      UNITY_BUILD_BATCH_SIZE ${SCORETRACK_UNITY_BATCH_SIZE})
target_include_directories(scoretrack_lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
# Position-independent whether or not the Python module is built (it links the library into a shared
# object), so a tree configured without SCORETRACK_PYTHON, e.g. demo.sh's build/, gains the module without
# recompiling the library (setup.py reuses it). No interposition: the calls inside the library are
# inlined as in an executable. (-ffp-contract=off keeps the arithmetic the same.)
set_target_properties(scoretrack_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(scoretrack_lib PRIVATE -fno-semantic-interposition)
target_link_libraries(scoretrack_lib PUBLIC simdjson::simdjson nlohmann_json::nlohmann_json
                      spdlog::spdlog Eigen3::Eigen Threads::Threads)
target_include_directories(scoretrack_lib PRIVATE ${NLOPT_INCLUDE_DIR})
target_link_libraries(scoretrack_lib PRIVATE ${NLOPT_CXX_LIBRARY})

file(GLOB SCORETRACK_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/*.cpp)
add_executable(scoretrack ${SCORETRACK_APP_SOURCES})
target_link_libraries(scoretrack PRIVATE scoretrack_lib CLI11::CLI11)
# Every command includes CLI11 (header-only): two batches, one per core.
set_target_properties(scoretrack PROPERTIES UNITY_BUILD ${SCORETRACK_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 9)

# The installed tool: the binary, the presets (also embedded) and the plotting scripts the binary runs,
# where it finds them from PREFIX/bin (apps/python_script.hpp), and bash completion.
include(GNUInstallDirs)
install(TARGETS scoretrack RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${SCORETRACK_PRESET_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/scoretrack/configs)
install(PROGRAMS ${CMAKE_SOURCE_DIR}/scripts/render_curves.py ${CMAKE_SOURCE_DIR}/scripts/render_scene.py
                 ${CMAKE_SOURCE_DIR}/scripts/plot_sweep.py ${CMAKE_SOURCE_DIR}/scripts/plot_detector_stats.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/scoretrack/scripts)
# The interpreter rule those scripts import from their own folder.
install(FILES ${CMAKE_SOURCE_DIR}/scripts/plotting_interpreter.py DESTINATION ${CMAKE_INSTALL_DATADIR}/scoretrack/scripts)
set(SCORETRACK_COMPLETION ${CMAKE_BINARY_DIR}/completion/scoretrack)
add_custom_command(OUTPUT ${SCORETRACK_COMPLETION}
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/completion
                   COMMAND $<TARGET_FILE:scoretrack> completion bash > ${SCORETRACK_COMPLETION}
                   DEPENDS scoretrack
                   COMMENT "Writing the bash completion")
add_custom_target(scoretrack_completion ALL DEPENDS ${SCORETRACK_COMPLETION})
install(FILES ${SCORETRACK_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)

# cpack -G DEB: a .deb of the above; its library dependencies are found by dpkg-shlibdeps.
set(CPACK_PACKAGE_NAME scoretrack)
set(CPACK_PACKAGE_VENDOR "scoretrack")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "nuScenes-style 3D multi-object tracking and its evaluation")
set(CPACK_PACKAGE_INSTALL_DIRECTORY scoretrack)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "scoretrack developers")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The plotting options (eval --render-curves, render) run the shipped scripts with matplotlib.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3, python3-matplotlib")
set(CPACK_STRIP_FILES ON)
include(CPack)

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
