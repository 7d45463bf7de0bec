# The Python module unjam._unjam: a thin pybind11 layer over the same layers as the program
# (the core knows nothing of Python). Debian's /usr/bin/python3 and pybind11-dev. The module is
# written to BUILD/python/, where python/unjam/_native.py finds it (UNJAM_BUILD_DIR, else
# the repository's build/); the source tree stays clean and build directories do not clash.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(unjam_python MODULE NO_EXTRAS module.cpp py_world.cpp py_config.cpp)
set_target_properties(unjam_python PROPERTIES OUTPUT_NAME _unjam
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(unjam_python PRIVATE unjam_run fmt::fmt)
# Installed into the package, where _native.py looks last (cli/CMakeLists.txt installs it).
install(TARGETS unjam_python LIBRARY DESTINATION ${UNJAM_PYTHON_INSTALL_DIR}/unjam)
