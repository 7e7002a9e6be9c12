# Test suites: one folder per solver discipline (named as in solver/), plus viz and app.
find_package(GTest REQUIRED)
include(GoogleTest)

# tests/common: the one scratch-folder helper (scratch.h; qt_scratch.h for the Qt tests),
# header-only, linked into every test target by telltale_add_gtest.
add_library(telltale_test_common INTERFACE)
target_include_directories(telltale_test_common INTERFACE ${PROJECT_SOURCE_DIR})

# telltale_add_gtest(NAME SOURCES ... LIBS ... LABELS ...)
# Each TEST becomes its own CTest entry; LABELS "solver" marks what the sanitizer pass runs.
function(telltale_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main telltale_test_common ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    TELLTALE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TELLTALE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "${ARG_LABELS}" ${ARG_PROPERTIES})
endfunction()

foreach(dir core geometry wind aero structure coupling io bodies vpp boundary_layer sweep cli viz app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    if(dir STREQUAL "viz" OR dir STREQUAL "app")
      if(TELLTALE_BUILD_GUI)
        add_subdirectory(${dir})
      endif()
    else()
      add_subdirectory(${dir})
    endif()
  endif()
endforeach()
