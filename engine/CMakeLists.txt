# ssl_engine: everything that computes. Qt Core/Gui/Network/SerialPort, OpenCV,
# Eigen, protobuf and the firmware's protocol/core — never Qt Widgets or Qwt
# (enforced by ssl_forbid_links in the top-level CMakeLists.txt).
add_library(ssl_engine STATIC "${PROJECT_SOURCE_DIR}/resources/resources.qrc")
# Modules: core control net sim vision tracking ai loop (the Engine itself).
foreach(module core control net sim vision tracking ai loop)
    file(GLOB_RECURSE module_sources CONFIGURE_DEPENDS
         "${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp"
         "${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.h")
    target_sources(ssl_engine PRIVATE ${module_sources})
endforeach()
target_include_directories(ssl_engine PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
find_package(Threads REQUIRED)
target_link_libraries(ssl_engine PUBLIC Qt5::Core Qt5::Gui Qt5::Network Qt5::SerialPort Eigen3::Eigen Threads::Threads ${OpenCV_LIBS})
target_include_directories(ssl_engine SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# The radio speaks the firmware's protocol; the simulator runs the robots' own
# firmware (core + host plant ports).
target_link_libraries(ssl_engine PUBLIC ssl_fw_host ssl_fw_protocol)

# The league's protobuf messages (net/proto/*.proto): generated code lives in
# its own library, compiled without our warnings and included as SYSTEM so
# -Werror never sees it. Headers: #include "ssl_vision_wrapper.pb.h" etc.
find_package(ZLIB REQUIRED)
add_subdirectory(net/proto)
target_link_libraries(ssl_engine PUBLIC ssl_proto ZLIB::ZLIB)
target_compile_options(ssl_engine PRIVATE ${SSL_WARNINGS})
target_compile_definitions(ssl_engine PUBLIC
    SSL_STATION_VERSION="${PROJECT_VERSION}"
    SSL_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
