add_executable(unjam main.cpp conventions.cpp run_commands.cpp inspect_command.cpp inspect_ensemble.cpp
                     measure_command.cpp
                     ensemble_commands.cpp columns_command.cpp
                     convert_command.cpp movie_command.cpp)
target_link_libraries(unjam PRIVATE unjam_run CLI11::CLI11 fmt::fmt MPI::MPI_CXX)
target_compile_definitions(unjam PRIVATE UNJAM_PYTHON_DIR="${PROJECT_SOURCE_DIR}/python")
add_dependencies(unjam unjam_git_revision)
target_include_directories(unjam PRIVATE ${UNJAM_REVISION_DIR})
target_compile_definitions(unjam PRIVATE UNJAM_VERSION="${PROJECT_VERSION}")

# cmake --install: the program, its bash completion and man page, and the Python package (with
# the compiled module when it is built) where Debian's python3 finds it under the prefix.
include(GNUInstallDirs)
install(TARGETS unjam RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/share/unjam.bash-completion
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME unjam)
install(FILES ${PROJECT_SOURCE_DIR}/share/unjam.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
execute_process(COMMAND /usr/bin/python3 -c
                "import sys; print(f'python{sys.version_info[0]}.{sys.version_info[1]}')"
                OUTPUT_VARIABLE unjam_python_version OUTPUT_STRIP_TRAILING_WHITESPACE)
set(UNJAM_PYTHON_INSTALL_DIR "lib/${unjam_python_version}/dist-packages"
    CACHE STRING "where cmake --install puts the Python package unjam (relative to the prefix)")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/unjam DESTINATION ${UNJAM_PYTHON_INSTALL_DIR}
        PATTERN __pycache__ EXCLUDE)
