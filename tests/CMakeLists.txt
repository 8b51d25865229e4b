# One test executable per module; each Catch2 test case becomes a CTest test.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(vsss_catch_main OBJECT catch_main.cpp)
target_link_libraries(vsss_catch_main PUBLIC Catch2::Catch2)
# Catch2's own runner (the whole framework: 161 s of compile time at -O2 under the sanitizers,
# 30 s in release) is not code under test: built unoptimised and uninstrumented in every preset.
target_compile_options(vsss_catch_main PRIVATE -O0 -g0 -fno-sanitize=all)

# vsss_test(<name> LABEL <label> SOURCES ... LIBS ...)
function(vsss_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:vsss_catch_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE VSSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             VSSS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  vsss_target_defaults(${name})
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

# The shipped coach tree loads and checks with the coach's node models.
add_test(NAME "strategy: the coach tree validates"
         COMMAND vsss bt validate --coach strategy/trees/coach.xml
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties("strategy: the coach tree validates" PROPERTIES LABELS strategy)
