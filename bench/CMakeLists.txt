# Benchmarks (Google Benchmark). Not part of the test suite; see docs/performance.md.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE tsunamix_app benchmark::benchmark)
  target_compile_options(${name} PRIVATE ${TSUNAMIX_HOT_FLAGS})
  tsunamix_use_dealii(${name})
endforeach()
