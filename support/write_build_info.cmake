# Run at build time (cmake -P) by the target orowan_build_info: writes the header with the git
# commit of the source tree, rewriting it only when the commit changes, so that a new commit is
# always what /provenance and `orowan --version` report, and an unchanged one rebuilds nothing.
# Inputs: SOURCE_DIR, OUTPUT, VERSION, BUILD_TYPE, COMPILER.
execute_process(COMMAND git -C ${SOURCE_DIR} describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE result)
if(NOT result EQUAL 0 OR commit STREQUAL "")
  set(commit unknown)  # not a git checkout (e.g. an unpacked release)
endif()
file(WRITE ${OUTPUT}.new
"#pragma once
// Generated at build time by support/write_build_info.cmake: do not edit.
// The build of orowan, for /provenance and `orowan --version`. The git commit is that of the
// source tree when it was built; \"-dirty\" marks uncommitted changes.
#define OROWAN_VERSION \"${VERSION}\"
#define OROWAN_GIT_COMMIT \"${commit}\"
#define OROWAN_BUILD_TYPE \"${BUILD_TYPE}\"
#define OROWAN_COMPILER \"${COMPILER}\"
")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OUTPUT}.new ${OUTPUT})
file(REMOVE ${OUTPUT}.new)
