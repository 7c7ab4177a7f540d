# One QtTest executable per tests/engine/<module>/tst_*.cpp.
file(GLOB engine_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/tst_*.cpp")

foreach(source IN LISTS engine_tests)
    get_filename_component(name "${source}" NAME_WE)
    get_filename_component(module_dir "${source}" DIRECTORY)
    get_filename_component(module "${module_dir}" NAME)
    ssl_add_test(${module}_${name} SOURCES "${source}" LIBS ssl_engine LABELS unit)
    target_compile_options(${module}_${name} PRIVATE ${SSL_WARNINGS})
endforeach()

# The layering check must fail configure on a wrong-way link.
add_test(NAME engine_layering_selftest
         COMMAND "${CMAKE_COMMAND}" -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/layering-selftest
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.cmake")
set_tests_properties(engine_layering_selftest PROPERTIES LABELS unit TIMEOUT 300)
