# The Python module `wbtune` (pybind11), built against Debian's own interpreter /usr/bin/python3
# whatever python3 comes first on PATH (e.g. pyenv's): the interpreter is fixed here, and the
# tests run it by its full path. Output: BUILD/python/wbtune.cpython-*.so, importable with
#   PYTHONPATH=BUILD/python /usr/bin/python3 -c 'import wbtune'
# and installed by `cmake --install` into PREFIX/WBTUNE_PYTHON_INSTALL_DIR.
set(WBTUNE_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the wbtune module is built for")
set(Python3_EXECUTABLE ${WBTUNE_PYTHON_EXECUTABLE})
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)  # uses the Python3 found above

pybind11_add_module(wbtune_python MODULE NO_EXTRAS  # NO_EXTRAS: no LTO, whose serial link is slow
  src/module.cpp src/conversions.cpp src/scenario_bindings.cpp src/optimize_bindings.cpp src/trial_program.cpp src/bo_bindings.cpp)
set_target_properties(wbtune_python PROPERTIES OUTPUT_NAME wbtune LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(wbtune_python PRIVATE wbtune_optim wbtune_execution wbtune_scenario wbtune_report wbtune_bo wbtune_record nlohmann_json::nlohmann_json)

set(WBTUNE_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the wbtune module, relative to CMAKE_INSTALL_PREFIX")
install(TARGETS wbtune_python LIBRARY DESTINATION ${WBTUNE_PYTHON_INSTALL_DIR})

if(WBTUNE_BUILD_TESTS)
  # pytest from Debian's python3-pytest, run by the same interpreter, one ctest entry per test
  # file (python_test_NAME); -p no:cacheprovider keeps the source tree clean.
  file(GLOB WBTUNE_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file IN LISTS WBTUNE_PYTHON_TESTS)
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python_${test_name}
             COMMAND ${WBTUNE_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(python_${test_name} PROPERTIES TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;WBTUNE_SOURCE_DIR=${PROJECT_SOURCE_DIR};WBTUNE_BINARY=$<TARGET_FILE:wbtune>;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
