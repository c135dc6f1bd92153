# Small operating-system helpers (running a child program). Depends on nothing of orowan.
add_library(orowan_support child_process.cpp)
target_include_directories(orowan_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(orowan_support PRIVATE orowan_options)

# support/build_info.hpp (generated): version, git commit, build type and compiler. The commit
# is read at every build, not only at configure time.
set(OROWAN_BUILD_INFO_DIR ${PROJECT_BINARY_DIR}/generated)
set(OROWAN_BUILD_INFO_HEADER ${OROWAN_BUILD_INFO_DIR}/support/build_info.hpp)
add_custom_target(orowan_build_info_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${OROWAN_BUILD_INFO_HEADER}
          -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/write_build_info.cmake
  BYPRODUCTS ${OROWAN_BUILD_INFO_HEADER}
  COMMENT "build info (git commit)")
add_library(orowan_build_info INTERFACE)
target_include_directories(orowan_build_info INTERFACE ${OROWAN_BUILD_INFO_DIR})
add_dependencies(orowan_build_info orowan_build_info_header)
