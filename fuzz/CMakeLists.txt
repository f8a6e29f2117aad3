# libFuzzer targets (clang only: the `fuzz` preset), one per parser that takes outside bytes. scripts/test
# runs each for a bounded time over its seed corpus in fuzz/corpus/<target>/ (docs/FUZZING.md).
add_custom_target(fuzzers)
function(flotilla_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  add_dependencies(fuzzers ${name})
endfunction()

# Knowledge base and gossip (kb/).
flotilla_add_fuzzer(fuzz_kb_decode fuzz_kb_decode.cpp)
target_link_libraries(fuzz_kb_decode PRIVATE flotilla_kb)

flotilla_add_fuzzer(fuzz_gossip_receive fuzz_gossip_receive.cpp)
target_link_libraries(fuzz_gossip_receive PRIVATE flotilla_kb)
