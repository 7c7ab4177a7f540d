cmake_minimum_required(VERSION 3.16)
project(ssl-station VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Control station and robot firmware for a RoboCup Small Size League team")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

# ccache, when the machine has it, makes rebuilds in several checkouts cheap;
# without it nothing changes.
find_program(SSL_CCACHE ccache)
if(SSL_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    set(CMAKE_C_COMPILER_LAUNCHER "${SSL_CCACHE}")
    set(CMAKE_CXX_COMPILER_LAUNCHER "${SSL_CCACHE}")
endif()

option(SSL_WERROR "Treat compiler warnings as errors" ON)
set(SSL_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wconversion
                 -Wno-sign-conversion)
if(SSL_WERROR)
    list(APPEND SSL_WARNINGS -Werror)
endif()

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Network SerialPort Svg Test)
find_package(Qwt 6.1 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d imgcodecs videoio)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Qt API that is gone in Qt 6 is a compile error here, so a port stays cheap.
add_compile_definitions(QT_DISABLE_DEPRECATED_BEFORE=0x050F00 QT_NO_KEYWORDS)

include(SslTesting)
include(SslLayering)
enable_testing()

# The firmware is its own CMake project; here it is built for the host so its
# protocol and control code are shared with the station and tested in CI.
add_subdirectory(firmware)
add_subdirectory(engine)
add_subdirectory(widgets)
add_subdirectory(app)
add_subdirectory(tests)

ssl_forbid_links(ssl_engine "Widgets" "[Qq]wt" "ssl_widgets" "ssl_app")
ssl_check_layering(${SSL_ENGINE_LAYERS})
