# Benchmarks (Google Benchmark): speed targets are measured here, never in timed tests.
find_package(benchmark REQUIRED)
file(GLOB _bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(_bench_srcs)
  add_executable(gengrasp_bench ${_bench_srcs})
  target_link_libraries(gengrasp_bench PRIVATE gengrasp::core benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(gengrasp_bench PRIVATE ${GENGRASP_TEST_DEFS})
  gengrasp_target_defaults(gengrasp_bench)
endif()
