# vsss_net: the league's wire protocols (FIRASim, VSSReferee) over UDP. The only place in the
# project that opens sockets; sim/ and strategy/ never see it (docs/NETWORK.md).
find_package(Protobuf REQUIRED)

set(vsss_net_protos
  ${CMAKE_CURRENT_SOURCE_DIR}/proto/common.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/proto/command.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/proto/replacement.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/proto/packet.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/proto/vssref_common.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/proto/vssref_command.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/proto/vssref_placement.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/proto/vsss_lockstep.proto)

# Generated C++ (no project warnings: it is protoc's code). Its headers are SYSTEM includes.
set(vsss_net_gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(vsss_net_cpp_out)
foreach(proto IN LISTS vsss_net_protos)
  get_filename_component(stem ${proto} NAME_WE)
  list(APPEND vsss_net_cpp_out ${vsss_net_gen}/${stem}.pb.cc ${vsss_net_gen}/${stem}.pb.h)
endforeach()
add_custom_command(OUTPUT ${vsss_net_cpp_out}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${vsss_net_gen}
  COMMAND protobuf::protoc -I ${CMAKE_CURRENT_SOURCE_DIR}/proto --cpp_out=${vsss_net_gen}
          ${vsss_net_protos}
  DEPENDS ${vsss_net_protos}
  COMMENT "protoc: C++ for the league's messages")
add_library(vsss_net_proto STATIC ${vsss_net_cpp_out})
target_include_directories(vsss_net_proto SYSTEM PUBLIC ${vsss_net_gen})
target_link_libraries(vsss_net_proto PUBLIC protobuf::libprotobuf)

# The same messages for Python clients (examples/): build/<preset>/python/*_pb2.py.
set(vsss_net_python ${PROJECT_BINARY_DIR}/python)
set(vsss_net_python_out)
foreach(proto IN LISTS vsss_net_protos)
  get_filename_component(stem ${proto} NAME_WE)
  list(APPEND vsss_net_python_out ${vsss_net_python}/${stem}_pb2.py)
endforeach()
add_custom_command(OUTPUT ${vsss_net_python_out}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${vsss_net_python}
  COMMAND protobuf::protoc -I ${CMAKE_CURRENT_SOURCE_DIR}/proto --python_out=${vsss_net_python}
          ${vsss_net_protos}
  DEPENDS ${vsss_net_protos}
  COMMENT "protoc: Python modules for the league's messages")
add_custom_target(vsss_net_python ALL DEPENDS ${vsss_net_python_out})

vsss_library(vsss_net
  SOURCES
    src/address.cpp
    src/udp.cpp
    src/wire.cpp
    src/hub.cpp
    src/play_client.cpp
    src/league_referee.cpp
  PUBLIC_LIBS vsss_sim vsss_net_proto
  PRIVATE_LIBS Threads::Threads)
