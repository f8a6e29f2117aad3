# Tests that need kernel devices this build machine lacks (SocketCAN vcan0, i2c-stub), including a CAN
# interface lost and restored at run time. scripts/vmtest builds this binary statically and runs it inside a
# qemu VM; here they register with CTest and skip with a message.
flotilla_add_test(vm_tests
  SOURCES
    ../dronecan/socketcan_transport_test.cpp
    dronecan_reopen_vm_test.cpp
    socketcan_vm_test.cpp
    i2c_stub_vm_test.cpp
  LIBS flotilla_dronecan flotilla_navio2)
