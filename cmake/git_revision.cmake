# Run at every build (target unjam_git_revision, src/run/CMakeLists.txt): writes OUT, the header
# that defines UNJAM_GIT_REVISION, the short revision of the source tree, and rewrites it only
# when the revision changed, so that an unchanged tree recompiles nothing. A revision taken at
# configure time instead stays behind every commit built without reconfiguring, and provenance.json
# then names the wrong program. A tree whose tracked files differ from HEAD gets "-dirty" after
# the revision: the binary is not that commit's.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY "${SOURCE_DIR}"
                OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(revision STREQUAL "")
  set(revision "unknown")
else()
  execute_process(COMMAND git diff --quiet HEAD -- WORKING_DIRECTORY "${SOURCE_DIR}"
                  RESULT_VARIABLE modified ERROR_QUIET)
  if(NOT modified EQUAL 0)
    string(APPEND revision "-dirty")
  endif()
endif()
set(text "// Written by cmake/git_revision.cmake at build time.\n#pragma once\n#define UNJAM_GIT_REVISION \"${revision}\"\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
