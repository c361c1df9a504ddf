include(GoogleTest)

# palpate_test(<source> <module library> [LABELS fast|slow])
# One executable per test file; ctest runs it. `fast` tests also run under the
# sanitizers in .ci/run.
function(palpate_test source library)
  cmake_parse_arguments(ARG "" "" "LABELS" ${ARGN})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${library} GTest::gtest_main GTest::gmock)
  # Shared helpers: #include "support/…".
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE PALPATE_DATA_DIR="${PALPATE_DATA_DIR}"
                                             PALPATE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(NOT ARG_LABELS)
    set(ARG_LABELS fast)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(evaluate)
add_subdirectory(objects)
add_subdirectory(reconstruct)
add_subdirectory(sim)
add_subdirectory(control)
add_subdirectory(experiment)
add_subdirectory(cli)
if(PALPATE_FUZZ)
  add_subdirectory(fuzz)
endif()

# The module dependency rules of docs/ARCHITECTURE.md, on the sources.
add_test(NAME Architecture.DependencyRules
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture_check.cmake)
set_tests_properties(Architecture.DependencyRules PROPERTIES LABELS fast)
