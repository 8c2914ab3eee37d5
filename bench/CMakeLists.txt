# Benchmarks (Google Benchmark). Built by default, never run by ctest: timings belong
# in docs/performance.md, not in pass/fail tests. scripts/bench runs the whole set.
add_executable(imp_bench
  scenes.cpp
  mesh_bench.cpp
  check_bench.cpp
)
target_include_directories(imp_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imp_bench PRIVATE imp_eval imp_mesh imp_field imp_tape benchmark::benchmark)
