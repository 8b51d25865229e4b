# vsss_bt: the behavior-tree engine (BehaviorTree.CPP v4 XML). Knows nothing about soccer.
find_package(tinyxml2 REQUIRED)

vsss_library(vsss_bt
  SOURCES
    src/blackboard.cpp
    src/controls.cpp
    src/decorators.cpp
    src/document.cpp
    src/error.cpp
    src/factory.cpp
    src/file_logger.cpp
    src/leaves.cpp
    src/observer.cpp
    src/ports.cpp
    src/script.cpp
    src/status.cpp
    src/suggest.cpp
    src/testing.cpp
    src/tree.cpp
    src/tree_builder.cpp
    src/tree_node.cpp
    src/value.cpp
    src/xml_document.cpp
  PRIVATE_LIBS tinyxml2::tinyxml2)

if(VSSS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VSSS_FUZZ needs clang (libFuzzer): configure with the 'fuzz' preset")
  endif()
  # Coverage instrumentation for the library, libFuzzer's main for the target.
  target_compile_options(vsss_bt PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  add_executable(fuzz_tree_xml fuzz/fuzz_tree_xml.cpp)
  target_link_libraries(fuzz_tree_xml PRIVATE vsss_bt)
  target_compile_options(fuzz_tree_xml PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_tree_xml PRIVATE -fsanitize=fuzzer,address,undefined)
  vsss_target_defaults(fuzz_tree_xml)
endif()
