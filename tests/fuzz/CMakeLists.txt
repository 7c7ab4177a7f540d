# libFuzzer target for the firmware's receive path (XBee frame parser,
# envelope, message parsers, RadioLink). The station builds with g++, so the
# fuzzer is compiled here by a custom command with clang++:
#   -fsanitize=fuzzer,address,undefined
# CTest runs it for SSL_FUZZ_RUNS inputs (bounded, a few seconds). Open-ended:
#   cmake -DSSL_FUZZ_RUNS=-1 ...            (CTest then runs until stopped), or
#   build/tests/fuzz/fuzz_xbee_parser build/tests/fuzz/corpus tests/fuzz/corpus
find_program(SSL_CLANGXX NAMES clang++ clang++-14)
if(NOT SSL_CLANGXX)
    message(STATUS "fuzz: clang++ not found; the libFuzzer target is skipped")
    return()
endif()

set(SSL_FUZZ_RUNS 200000 CACHE STRING "libFuzzer -runs for the CTest run of fuzz_xbee_parser (-1 = unbounded)")

set(fw "${PROJECT_SOURCE_DIR}/firmware")
set(fuzz_bin "${CMAKE_CURRENT_BINARY_DIR}/fuzz_xbee_parser")
set(fuzz_sources
    "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_xbee_parser.cpp"
    "${fw}/core/RadioLink.cpp")
file(GLOB fuzz_headers CONFIGURE_DEPENDS "${fw}/protocol/*.h" "${fw}/core/*.h" "${fw}/hal/*.h")
add_custom_command(
    OUTPUT "${fuzz_bin}"
    COMMAND "${SSL_CLANGXX}" -std=c++17 -g -O1 -fno-omit-frame-pointer
            -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -Wall -Wextra -Wconversion -Wno-sign-conversion -Werror
            -I "${PROJECT_SOURCE_DIR}" ${fuzz_sources} -o "${fuzz_bin}"
    DEPENDS ${fuzz_sources} ${fuzz_headers}
    COMMENT "Building libFuzzer target fuzz_xbee_parser with clang++"
    VERBATIM)
add_custom_target(ssl_fuzz_xbee_parser ALL DEPENDS "${fuzz_bin}")

# The first corpus directory is libFuzzer's output: keep it in the build tree
# and read the committed seeds from the source tree.
set(work_corpus "${CMAKE_CURRENT_BINARY_DIR}/corpus")
file(MAKE_DIRECTORY "${work_corpus}")
add_test(NAME fuzz_xbee_parser
    COMMAND "${fuzz_bin}" -runs=${SSL_FUZZ_RUNS} -seed=1 -max_len=512 -print_final_stats=1
            "${work_corpus}" "${CMAKE_CURRENT_SOURCE_DIR}/corpus")
set_tests_properties(fuzz_xbee_parser PROPERTIES LABELS "firmware;fuzz" TIMEOUT 120)
