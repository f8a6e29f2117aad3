# kb/: the knowledge base, its codec, text form and snapshots, and the UDP gossip transport (docs/KB.md,
# docs/PROTOCOL.md).
add_library(flotilla_kb STATIC
  value.cpp
  value_text.cpp
  csv.cpp
  knowledge_base.cpp
  codec.cpp
  snapshot.cpp
  # gossip: wire format, receiver, transport, authentication, replay window, boot epoch
  transport_config.cpp
  key_file.cpp
  boot_epoch.cpp
  replay_window.cpp
  gossip_wire.cpp
  gossip_receiver.cpp
  gossip_faults.cpp
  lockstep_inbox.cpp
  udp_socket.cpp
  gossip_transport.cpp
)
target_include_directories(flotilla_kb PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flotilla_kb PUBLIC sodium_static Threads::Threads PRIVATE flotilla_warnings)
