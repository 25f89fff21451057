# Google Benchmark programs: bench/bench_<name>.cpp -> bench_<name>, run by bench/run.sh.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE crackkit_gen crackkit_fracture crackkit_cells crackkit_grow crackkit_core benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE CRACKKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()
