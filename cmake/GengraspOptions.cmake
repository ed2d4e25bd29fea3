# Warnings and sanitizers for the project's own targets.
set(GENGRASP_WARNINGS -Wall -Wextra -Wno-unused-parameter)
if(GENGRASP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# gengrasp_target_defaults(target): warnings, include root.
function(gengrasp_target_defaults target)
  target_compile_options(${target} PRIVATE ${GENGRASP_WARNINGS})
endfunction()
