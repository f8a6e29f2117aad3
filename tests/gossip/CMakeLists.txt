flotilla_add_test(gossip_tests
  SOURCES replay_window_test.cpp key_file_test.cpp boot_epoch_test.cpp transport_config_test.cpp
          gossip_wire_test.cpp gossip_receiver_test.cpp protocol_doc_test.cpp gossip_transport_test.cpp
          lockstep_inbox_test.cpp gossip_lockstep_test.cpp gossip_deletion_test.cpp
  LIBS flotilla_kb flotilla_test_support)
target_compile_definitions(gossip_tests PRIVATE FLOTILLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
