# Included by the top-level CMakeLists.txt, before any target, when
# NARROWGAP_FUZZ is ON: every target of the build (the framework library the
# fuzz targets link) gets libFuzzer's coverage instrumentation, AddressSanitizer
# and UndefinedBehaviorSanitizer. The fuzz targets themselves add
# -fsanitize=fuzzer (libFuzzer's main) in fuzz/CMakeLists.txt.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "NARROWGAP_FUZZ needs clang (libFuzzer), got ${CMAKE_CXX_COMPILER_ID}: "
                      "configure with -DCMAKE_CXX_COMPILER=clang++-14 (scripts/fuzz does)")
endif()
if(NARROWGAP_SANITIZE)
  message(FATAL_ERROR "NARROWGAP_FUZZ already builds with ASan and UBSan; leave NARROWGAP_SANITIZE OFF")
endif()
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer -g)
add_link_options(-fsanitize=address,undefined)
