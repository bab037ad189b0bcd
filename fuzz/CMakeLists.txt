# libFuzzer targets, one per reader of outside input (docs/reliability.md, "Fuzzing"). Configure with clang:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DSCORETRACK_FUZZ=ON -DSCORETRACK_BUILD_TESTS=OFF
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SCORETRACK_FUZZ needs clang (libFuzzer): set CXX=clang++")
endif()
set(SCORETRACK_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
# Only the modules holding readers, instrumented for coverage (building the whole library with
# instrumentation would double the build for code no target reaches).
set(SCORETRACK_FUZZ_LIB_SOURCES
    src/core/input_file.cpp src/core/interrupt.cpp src/eval/eval_config.cpp src/eval/ground_truth.cpp src/eval/gt_loader.cpp src/eval/python_json.cpp
    src/eval/table_stream.cpp src/eval/tracking_results.cpp src/eval/parallel_for.cpp src/eval/numpy_compat.cpp
    src/tracking/tracker_config.cpp src/tracking/score_model.cpp src/tracking/fusion_config.cpp
    src/tracking/hungarian_associator.cpp
    src/sweep/parameter_grid.cpp
    src/persist/ois_input.cpp src/persist/camera.cpp src/persist/image_box.cpp src/persist/json_fields.cpp)
# The tracker config reads the kalman and fusion objects, whose checks name the solvers, costs and models.
file(GLOB SCORETRACK_FUZZ_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/io/*.cpp
     ${CMAKE_SOURCE_DIR}/src/tracking/kalman/*.cpp)
list(TRANSFORM SCORETRACK_FUZZ_LIB_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/)
# The configs read a preset name through core/presets.hpp: the embedded configs/*.json, generated here too.
set(SCORETRACK_FUZZ_PRESETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_presets.cpp)
add_custom_command(
  OUTPUT ${SCORETRACK_FUZZ_PRESETS_CPP}
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_SOURCE_DIR}/configs -DOUT=${SCORETRACK_FUZZ_PRESETS_CPP}
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_presets.cmake
  DEPENDS ${SCORETRACK_PRESET_FILES} ${CMAKE_SOURCE_DIR}/cmake/embed_presets.cmake
  COMMENT "Embedding configs/*.json")
add_library(scoretrack_fuzz_lib STATIC ${SCORETRACK_FUZZ_LIB_SOURCES} ${SCORETRACK_FUZZ_IO_SOURCES}
            ${CMAKE_SOURCE_DIR}/src/core/presets.cpp ${SCORETRACK_FUZZ_PRESETS_CPP})
target_include_directories(scoretrack_fuzz_lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(scoretrack_fuzz_lib PUBLIC simdjson::simdjson nlohmann_json::nlohmann_json
                      spdlog::spdlog Eigen3::Eigen Threads::Threads)
target_compile_options(scoretrack_fuzz_lib PRIVATE -fsanitize=fuzzer-no-link ${SCORETRACK_FUZZ_FLAGS})
target_link_options(scoretrack_fuzz_lib PUBLIC -fsanitize=address,undefined)

file(GLOB SCORETRACK_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# fuzz/fuzz_NAME.cpp is the target fuzz_NAME (the prefix keeps the file names apart from the library's
# src/<module>/NAME.cpp that each target reads).
foreach(src ${SCORETRACK_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${SCORETRACK_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE scoretrack_fuzz_lib)
endforeach()
