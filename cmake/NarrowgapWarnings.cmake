# narrowgap_project_target(<target>): the flags every target of this project's
# own code gets: strict warnings as errors and, with NARROWGAP_SANITIZE, ASan
# and UBSan. Dependencies' headers come in as SYSTEM and are not held to them.
function(narrowgap_project_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -Wno-error=deprecated-declarations)
  # GCC 12 reports bogus -Wrestrict on std::string concatenation at -O2/-O3
  # (GCC bug 105329, fixed in GCC 13).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(NARROWGAP_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
    # The sanitizers' instrumentation makes GCC's -Wmaybe-uninitialized report
    # libstdc++'s own std::regex and std::function internals (false positives
    # GCC's manual warns of); the normal build keeps the warning as an error.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-error=maybe-uninitialized)
    endif()
  endif()
endfunction()
