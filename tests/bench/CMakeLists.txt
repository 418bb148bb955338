# Benchmarks: one Google Benchmark executable per bench_*.cpp. Not part of ctest timing;
# each prints ratios against the baseline it measures in the same run.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_custom_target(benchmarks)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE chromaplan_core benchmark::benchmark chromaplan_warnings)
  add_dependencies(benchmarks ${name})
endforeach()
