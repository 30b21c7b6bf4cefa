# narrowgap_project_target(<target>): the flags every target of this project's
# own code gets: strict warnings as errors and, with NARROWGAP_SANITIZE, ASan
# and UBSan. Dependencies' headers come in as SYSTEM and are not held to them.
function(narrowgap_project_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -Wno-error=deprecated-declarations)
  if(NARROWGAP_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
