// libFuzzer target: the manikin file reader (loadManikinFile).
#include <cstdint>

#include "fuzz_support.h"
#include "narrowgap/manikin/builder.h"
#include "narrowgap/manikin/manikin_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file = narrowgap::fuzz::scratchFolder() / "manikin.yaml";
  narrowgap::fuzz::writeInput(file, data, size);
  narrowgap::fuzz::expectOnlyInputErrors("loadManikinFile", [&] { (void)narrowgap::loadManikinFile(file); });
  return 0;
}
