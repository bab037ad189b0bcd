# The _scoretrack extension module. pybind11 comes from Debian's pybind11-dev; the interpreter is the
# one CMake finds (or Python_EXECUTABLE / the one running pip), never a fixed path.
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

file(GLOB SCORETRACK_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_scoretrack ${SCORETRACK_PYTHON_SOURCES})
target_link_libraries(_scoretrack PRIVATE scoretrack_lib)
# Every binding includes pybind11: two combined batches, one per core (SCORETRACK_UNITY_BUILD).
set_target_properties(_scoretrack PROPERTIES UNITY_BUILD ${SCORETRACK_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 4)

# A package directory next to the build: build-dir/python/scoretrack/{__init__.py, _scoretrack*.so, ...},
# importable with PYTHONPATH=build-dir/python (what scripts/test.sh does).
set(SCORETRACK_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/scoretrack)
set_target_properties(_scoretrack PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SCORETRACK_PACKAGE_DIR})
file(GLOB SCORETRACK_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scoretrack/*)
foreach(f ${SCORETRACK_PYTHON_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(TARGET _scoretrack POST_BUILD
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${SCORETRACK_PACKAGE_DIR}/${name})
endforeach()
