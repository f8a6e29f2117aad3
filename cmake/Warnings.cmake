# One interface target carries the project's warning and sanitizer flags.
add_library(flotilla_warnings INTERFACE)
target_compile_options(flotilla_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(FLOTILLA_WERROR)
  target_compile_options(flotilla_warnings INTERFACE -Werror)
  # GCC 12 reports false array-bounds/stringop-overflow positives inside libstdc++'s vector::insert at -O2
  # (GCC PR 107852, 106199); keep them visible but not fatal.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(flotilla_warnings INTERFACE -Wno-error=array-bounds -Wno-error=stringop-overflow)
  endif()
endif()
if(FLOTILLA_SANITIZE)
  string(REPLACE "," ";" _sans "${FLOTILLA_SANITIZE}")
  foreach(s ${_sans})
    add_compile_options(-fsanitize=${s})
    add_link_options(-fsanitize=${s})
  endforeach()
  add_compile_options(-fno-omit-frame-pointer -fno-sanitize-recover=all)
endif()
if(FLOTILLA_FUZZ)
  # Instrument all of our code for coverage; only the fuzzer executables link libFuzzer's main.
  # Undefined behaviour aborts (instead of printing and going on), so the fuzzer records it as a finding.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
