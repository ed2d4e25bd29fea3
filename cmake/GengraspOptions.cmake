# Warnings and sanitizers for the project's own targets.
set(GENGRASP_WARNINGS -Wall -Wextra -Wno-unused-parameter)
if(GENGRASP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # --as-needed as in the default build (Debian's gcc drops it with -fsanitize), so
  # a program links the same libraries either way (tests/check_core_deps.sh).
  add_link_options(-fsanitize=address,undefined -Wl,--as-needed)
endif()

if(GENGRASP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GENGRASP_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# gengrasp_target_defaults(target): warnings, include root.
function(gengrasp_target_defaults target)
  target_compile_options(${target} PRIVATE ${GENGRASP_WARNINGS})
endfunction()
