# The Python bindings (issue 15): the extension module fineplan._fineplan
# (pybind11, Debian's pybind11-dev) next to the package python/fineplan/, both
# in <build>/python so that `PYTHONPATH=<build>/python python3 -c "import
# fineplan"` works from the build tree. Debian's /usr/bin/python3 (its headers
# are python3-dev's) when present.
if(EXISTS /usr/bin/python3 AND NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 REQUIRED CONFIG)
pybind11_add_module(fineplan_python MODULE NO_EXTRAS module.cpp)
set_target_properties(fineplan_python PROPERTIES
  OUTPUT_NAME _fineplan
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/fineplan)
target_link_libraries(fineplan_python PRIVATE fineplan::io)
target_compile_options(fineplan_python PRIVATE -Wall -Wextra)
# The pure-Python part of the package, copied next to the module.
configure_file(fineplan/__init__.py ${PROJECT_BINARY_DIR}/python/fineplan/__init__.py COPYONLY)
# `cmake --install`: the package under the prefix, where Debian's python3
# finds it for the default prefix /usr/local
# (/usr/local/lib/python3.11/dist-packages); FINEPLAN_PYTHON_INSTALL_DIR
# (relative to the prefix) places it elsewhere.
set(FINEPLAN_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "where cmake --install puts the Python package fineplan (relative to the prefix)")
install(TARGETS fineplan_python LIBRARY DESTINATION ${FINEPLAN_PYTHON_INSTALL_DIR}/fineplan)
install(FILES fineplan/__init__.py DESTINATION ${FINEPLAN_PYTHON_INSTALL_DIR}/fineplan)
