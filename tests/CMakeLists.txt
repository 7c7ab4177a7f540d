# Tests mirror the source tree; each folder registers its own executables
# with ssl_add_test (cmake/SslTesting.cmake).
set(test_dirs engine widgets app e2e bench)
if(SSL_BUILD_FIRMWARE)
    list(APPEND test_dirs firmware fuzz)
endif()
foreach(dir IN LISTS test_dirs)
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
        add_subdirectory(${dir})
    endif()
endforeach()
