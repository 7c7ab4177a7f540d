# ssl_app: the main window and the headless command line, as a library so the
# CLI is testable; ssl-station is main.cpp on top of it.
file(GLOB app_sources CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
list(REMOVE_ITEM app_sources "${CMAKE_CURRENT_SOURCE_DIR}/main.cpp")
add_library(ssl_app STATIC ${app_sources})
target_include_directories(ssl_app PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ssl_app PUBLIC ssl_widgets ssl_engine)
target_compile_options(ssl_app PRIVATE ${SSL_WARNINGS})

add_executable(ssl-station main.cpp)
target_link_libraries(ssl-station PRIVATE ssl_app)
target_compile_options(ssl-station PRIVATE ${SSL_WARNINGS})
install(TARGETS ssl-station RUNTIME DESTINATION bin)
