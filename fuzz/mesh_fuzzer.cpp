// libFuzzer target: one mesh reader (loadMesh), chosen at build time by the
// file extension NARROWGAP_FUZZ_MESH_EXTENSION (".stl", ".obj", ".ply"), since
// loadMesh dispatches on the extension. Built once per format (fuzz/CMakeLists.txt).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz_support.h"
#include "narrowgap/scene/mesh_io.h"

#ifndef NARROWGAP_FUZZ_MESH_EXTENSION
#error "NARROWGAP_FUZZ_MESH_EXTENSION must name the format, e.g. \".stl\""
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace narrowgap;
  static const std::filesystem::path file = fuzz::scratchFolder() / ("input" NARROWGAP_FUZZ_MESH_EXTENSION);
  fuzz::writeInput(file, data, size);
  fuzz::expectOnlyInputErrors("loadMesh", [&] {
    const auto mesh = loadMesh(file);
    // A mesh that was accepted must be usable: indices in range, coordinates finite.
    for (const auto& t : mesh->triangles) {
      for (int k = 0; k < 3; ++k) {
        if (t[k] < 0 || static_cast<std::size_t>(t[k]) >= mesh->vertices_mm.size()) {
          std::fprintf(stderr, "narrowgap fuzz: loadMesh accepted a triangle index out of range\n");
          std::abort();
        }
      }
    }
    for (const auto& v : mesh->vertices_mm) {
      if (!v.allFinite()) {
        std::fprintf(stderr, "narrowgap fuzz: loadMesh accepted a non-finite vertex\n");
        std::abort();
      }
    }
  });
  return 0;
}
