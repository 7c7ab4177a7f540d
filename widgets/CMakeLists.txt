# ssl_widgets: panels and views over the engine's value types (Qt Widgets, Qwt).
file(GLOB widget_sources CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.h"
     "${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*/*.h")
add_library(ssl_widgets STATIC ${widget_sources})
# Includes name the folder: "widgets/vision/CameraTuningPanel.h", never
# shadowing engine/vision.
target_include_directories(ssl_widgets PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(ssl_widgets PUBLIC ssl_engine Qt5::Widgets Qt5::Svg Qwt::Qwt)
target_compile_options(ssl_widgets PRIVATE ${SSL_WARNINGS})
# Qwt's headers are not -Wshadow/-Wconversion clean; keep them out of our warnings.
get_target_property(_qwt_inc Qwt::Qwt INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(ssl_widgets SYSTEM PUBLIC ${_qwt_inc})
