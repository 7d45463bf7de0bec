# Tests mirror the library's folders; each folder adds its own executables with unjam_add_test.
include(GoogleTest)
# unjam_add_test(NAME SOURCES... LIBS libs... [LABELS labels...])
function(unjam_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
endfunction()

foreach(area core model contacts solver measure protocols config io run python bindings cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# Formatting: every C++ file of the tree as clang-format writes it (.clang-format).
add_test(NAME clang_format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)
set_tests_properties(clang_format PROPERTIES LABELS format TIMEOUT 120)
