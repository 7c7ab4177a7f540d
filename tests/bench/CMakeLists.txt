# Benchmarks: plain executables run by ./scripts/bench (full) and by CTest in
# --smoke mode (label "bench"), which only proves they run. Nothing here fails
# on wall-clock time.
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")

foreach(source IN LISTS bench_sources)
    get_filename_component(name "${source}" NAME_WE)
    add_executable(${name} "${source}" BenchTimer.h)
    target_link_libraries(${name} PRIVATE ssl_engine)
    target_compile_options(${name} PRIVATE ${SSL_WARNINGS})
    add_test(NAME ${name}_smoke COMMAND ${name} --smoke)
    set_tests_properties(${name}_smoke PROPERTIES LABELS bench TIMEOUT 300)
endforeach()
