# Benchmarks: speed and memory goals live here, never in timed tests.
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE vsss_sim box2d::box2d)
vsss_target_defaults(bench_sim)

add_executable(bench_match bench_match.cpp)
target_link_libraries(bench_match PRIVATE vsss_strategy)
vsss_target_defaults(bench_match)

add_executable(bench_bt bench_bt.cpp)
target_link_libraries(bench_bt PRIVATE vsss_bt)
vsss_target_defaults(bench_bt)

add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE vsss_render)
vsss_target_defaults(bench_render)

add_executable(bench_tournament bench_tournament.cpp)
target_link_libraries(bench_tournament PRIVATE vsss_app)
vsss_target_defaults(bench_tournament)

add_executable(bench_soak bench_soak.cpp)
target_link_libraries(bench_soak PRIVATE vsss_app)
vsss_target_defaults(bench_soak)
add_executable(bench_net bench_net.cpp)
target_link_libraries(bench_net PRIVATE vsss_net vsss_app Threads::Threads)
vsss_target_defaults(bench_net)
add_executable(bench_keeper_battery bench_keeper_battery.cpp)
target_link_libraries(bench_keeper_battery PRIVATE vsss_app)
vsss_target_defaults(bench_keeper_battery)

add_executable(bench_attack_battery bench_attack_battery.cpp)
target_link_libraries(bench_attack_battery PRIVATE vsss_app)
vsss_target_defaults(bench_attack_battery)

add_executable(bench_reach_battery bench_reach_battery.cpp)
target_link_libraries(bench_reach_battery PRIVATE vsss_app)
vsss_target_defaults(bench_reach_battery)

add_executable(bench_render_report bench_render_report.cpp)
target_link_libraries(bench_render_report PRIVATE vsss_app)
target_compile_definitions(bench_render_report PRIVATE VSSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vsss_target_defaults(bench_render_report)
