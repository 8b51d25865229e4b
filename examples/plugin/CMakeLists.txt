# The example plugin (docs/EXTENDING.md): a shared library vsss loads with --plugin. It uses the
# project's headers and resolves their functions from the vsss executable that loads it (which
# exports them: ENABLE_EXPORTS in app/CMakeLists.txt), so it links none of the libraries.
add_library(vsss_example_plugin MODULE example_plugin.cpp)
foreach(lib vsss_app_io vsss_app_teams vsss_sim vsss_strategy vsss_bt vsss_render cxxopts::cxxopts Eigen3::Eigen
            box2d::box2d)
  target_include_directories(vsss_example_plugin PRIVATE
    $<TARGET_PROPERTY:${lib},INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_definitions(vsss_example_plugin PRIVATE
    $<TARGET_PROPERTY:${lib},INTERFACE_COMPILE_DEFINITIONS>)
endforeach()
# Only the entry point is exported (VSSS_PLUGIN_EXPORT in the source).
set_target_properties(vsss_example_plugin PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                     VISIBILITY_INLINES_HIDDEN ON)
vsss_target_defaults(vsss_example_plugin)
