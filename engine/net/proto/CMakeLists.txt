# ssl_proto: C++ for the league's .proto files in this folder. Generated code
# is compiled without our warnings and its headers are SYSTEM includes, so
# -Werror never sees it. Include as "ssl_vision_wrapper.pb.h" etc.
# The league's simulation protocol (ssl_simulation_*.proto, ssl_gc_common.proto,
# vendored from RoboCup-SSL/ssl-simulation-protocol) is in package sslsim;
# ssl_simulation_config.proto needs protobuf's google/protobuf/any.proto.
find_package(Protobuf REQUIRED)
file(GLOB ssl_proto_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.proto")
add_library(ssl_proto STATIC ${ssl_proto_files})
set_target_properties(ssl_proto PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
target_link_libraries(ssl_proto PUBLIC protobuf::libprotobuf)
protobuf_generate(TARGET ssl_proto LANGUAGE cpp PROTOC_OUT_DIR "${CMAKE_CURRENT_BINARY_DIR}")
target_include_directories(ssl_proto SYSTEM PUBLIC "${CMAKE_CURRENT_BINARY_DIR}")
