flotilla_add_test(dronecan_test
  SOURCES
    actuator_array_command_test.cpp
    bit_stream_test.cpp
    can_id_test.cpp
    dronecan_platform_test.cpp
    dronecan_reopen_test.cpp
    dsdl_signature_test.cpp
    esc_raw_command_test.cpp
    esc_status_test.cpp
    float16_test.cpp
    gnss_fix2_test.cpp
    loopback_bus_test.cpp
    node_status_test.cpp
    node_test.cpp
    reassembler_test.cpp
    transfer_crc_test.cpp
    transfer_test.cpp
  LIBS flotilla_dronecan)
# Needs a kernel with SocketCAN and a vcan0 interface (the VM test); skips with a message otherwise.
flotilla_add_test(dronecan_socketcan_test SOURCES socketcan_transport_test.cpp LIBS flotilla_dronecan)
