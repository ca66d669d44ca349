# The Python module (docs/python.md): _gaitlab, built from the same
# libraries as the executable, and the package around it, laid out under
# ${CMAKE_BINARY_DIR}/python so that PYTHONPATH=build/python imports it.
# NO_EXTRAS: no LTO (GCC 12 reports false -Wstringop-overflow in libstdc++
# under it); hidden visibility as pybind11 recommends.
pybind11_add_module(_gaitlab NO_EXTRAS module.cpp arrays.cpp keyword_options.cpp)
set_target_properties(_gaitlab PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(_gaitlab PRIVATE ${CMAKE_SOURCE_DIR}/src ${GAITLAB_GENERATED})
add_dependencies(_gaitlab gaitlab_version)
target_link_libraries(_gaitlab PRIVATE gaitlab_core gaitlab_warnings)
set(GAITLAB_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/gaitlab)
set_target_properties(_gaitlab PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GAITLAB_PYTHON_DIR})
add_custom_command(TARGET _gaitlab POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/gaitlab/__init__.py
          ${GAITLAB_PYTHON_DIR}/__init__.py)
