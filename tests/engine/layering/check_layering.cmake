# Configures the project into a scratch folder with a deliberate wrong-way
# link (vision → sim) and expects configure to fail with the layering
# message. Run by CTest (engine_layering_selftest); -DSOURCE=… -DSCRATCH=…
execute_process(
    COMMAND "${CMAKE_COMMAND}" -S "${SOURCE}" -B "${SCRATCH}" -DSSL_LAYERING_SELFTEST=vision:sim
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(REMOVE_RECURSE "${SCRATCH}")
if(rc EQUAL 0)
    message(FATAL_ERROR "configure succeeded with a vision → sim link; the layering check did not fire")
endif()
if(NOT err MATCHES "layering: engine module 'vision' must not depend on 'sim'")
    message(FATAL_ERROR "configure failed, but not on the layering check:\n${err}")
endif()
message(STATUS "layering check fired as expected")
