# One test executable per module; each Catch2 test case becomes a CTest test.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(vsss_catch_main OBJECT catch_main.cpp)
target_link_libraries(vsss_catch_main PUBLIC Catch2::Catch2)
# Catch2's own runner (the whole framework: 161 s of compile time at -O2 under the sanitizers,
# 30 s in release) is not code under test: built unoptimised and uninstrumented in every preset.
target_compile_options(vsss_catch_main PRIVATE -O0 -g0 -fno-sanitize=all)

# catch.hpp precompiled once per build and reused by every test file: parsing it was 1.5 s of the
# 2.7 s a typical test file took to compile (tests/sim/test_world.cpp at -O3, GCC 12), in each of
# the 64 test files of the release and the asan builds. The header is compiled with the tests'
# own flags (the sanitizers too), unlike the runner above. -Winvalid-pch: a header GCC cannot use
# fails the build (warnings are errors in CI) instead of being parsed again silently.
function(vsss_test_flags target)
  target_link_libraries(${target} PRIVATE Catch2::Catch2)
  target_compile_definitions(${target} PRIVATE VSSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               VSSS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_compile_options(${target} PRIVATE -Winvalid-pch)
  vsss_target_defaults(${target})
  # GCC 12 at -O3 reports std::string's inlined copies in string concatenations of test literals
  # as out of bounds (false positives: GCC bugs 105329 and 105651); the sanitizer build checks
  # the real bounds of the same code.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-stringop-overflow)
  endif()
  # ccache caches a file compiled with a precompiled header only with this sloppiness.
  if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
    set_property(TARGET ${target} PROPERTY CXX_COMPILER_LAUNCHER
                 ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros
                 ${CMAKE_CXX_COMPILER_LAUNCHER})
  endif()
endfunction()
add_library(vsss_catch_pch OBJECT catch_pch.cpp)
vsss_test_flags(vsss_catch_pch)
target_precompile_headers(vsss_catch_pch PRIVATE <catch2/catch.hpp>)

# vsss_test(<name> LABEL <label> SOURCES ... LIBS ...)
function(vsss_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:vsss_catch_main>)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  vsss_test_flags(${name})
  target_precompile_headers(${name} REUSE_FROM vsss_catch_pch)
  catch_discover_tests(${name} TEST_PREFIX "${ARG_LABEL}: " PROPERTIES LABELS ${ARG_LABEL})
endfunction()

add_subdirectory(sim)
add_subdirectory(strategy)
add_subdirectory(render)
add_subdirectory(scenario)
add_subdirectory(bt)
add_subdirectory(app)
add_subdirectory(net)

# Every scenario file is its own test, labelled by its folder. A failure writes its report under
# the build tree (the path is printed).
file(GLOB_RECURSE scenario_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
foreach(file IN LISTS scenario_files)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${file})
  get_filename_component(folder ${rel} DIRECTORY)
  get_filename_component(folder ${folder} NAME)
  get_filename_component(stem ${rel} NAME_WE)
  add_test(NAME "scenario: ${folder}/${stem}"
           COMMAND vsss scenario ${rel} --report ${CMAKE_BINARY_DIR}/scenario-reports
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("scenario: ${folder}/${stem}" PROPERTIES LABELS "scenario;${folder}")
endforeach()

# Every command shown in README.md and docs/*.md runs as shown (tests/docs/not_run.txt lists the
# few it does not run, with the reason), in document order in a scratch folder. Not in the
# sanitizer build: the same commands, minutes longer there, and the other tests already run
# each code path under the sanitizers. COST: the longest test starts first under ctest -j.
if(NOT VSSS_SANITIZE)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME "docs: every command shown in README.md and docs/ runs as shown"
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_commands.py
                   ${PROJECT_SOURCE_DIR} $<TARGET_FILE:vsss>)
  set_tests_properties("docs: every command shown in README.md and docs/ runs as shown"
                       PROPERTIES LABELS docs TIMEOUT 1500 COST 1000)
endif()

# The shipped coach tree loads and checks with the coach's node models.
add_test(NAME "strategy: the coach tree validates"
         COMMAND vsss bt validate --coach strategy/trees/coach.xml
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties("strategy: the coach tree validates" PROPERTIES LABELS strategy)
