// libFuzzer target: the study loader (loadStudy) with --set overrides.
//
// Input: the study file's text; if it holds a line "#--set", every line after
// that one is a --set override "KEY=VALUE" (the line itself is a YAML comment,
// so a seed stays a valid study). The study is written into a copy of the
// shipped configs/ and tests/data/ folders made once per process, so that the
// scene, mesh and manikin files a seed names resolve and are read too:
//
//   <scratch>/root/studies/input.yaml   the input
//   <scratch>/root/studies/meshes/      configs/tests/meshes, configs/scenes/meshes
//   <scratch>/root/scenes/              configs/scenes, tests/data/scenes
//   <scratch>/root/meshes/              tests/data/meshes
//   <scratch>/root/manikins/            configs/manikins, tests/data/manikins
#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_support.h"
#include "narrowgap/study/study.h"

namespace {

namespace fs = std::filesystem;

fs::path g_input;

void copyInto(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::skip_existing);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const fs::path source = NARROWGAP_SOURCE_DIR;
  const fs::path root = narrowgap::fuzz::scratchFolder() / "root";
  copyInto(source / "configs/tests/meshes", root / "studies/meshes");
  copyInto(source / "configs/scenes/meshes", root / "studies/meshes");
  copyInto(source / "configs/scenes", root / "scenes");
  copyInto(source / "tests/data/scenes", root / "scenes");
  copyInto(source / "tests/data/meshes", root / "meshes");
  copyInto(source / "configs/manikins", root / "manikins");
  copyInto(source / "tests/data/manikins", root / "manikins");
  g_input = root / "studies/input.yaml";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string_view study = text;
  std::vector<std::string> overrides;
  constexpr std::string_view kMarker = "#--set\n";
  std::size_t marker = text.rfind(kMarker, 0) == 0 ? 0 : text.find("\n#--set\n");
  if (marker != std::string_view::npos) {
    const std::size_t begin = marker + (marker == 0 ? kMarker.size() : kMarker.size() + 1);
    study = text.substr(0, marker);
    std::size_t line = begin;
    while (line < text.size()) {
      const std::size_t end = std::min(text.find('\n', line), text.size());
      overrides.emplace_back(text.substr(line, end - line));
      line = end + 1;
    }
  }
  narrowgap::fuzz::writeInput(g_input, reinterpret_cast<const std::uint8_t*>(study.data()), study.size());
  narrowgap::fuzz::expectOnlyInputErrors("loadStudy", [&] { (void)narrowgap::loadStudy(g_input, overrides); });
  return 0;
}
