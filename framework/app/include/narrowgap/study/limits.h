// Limits on what the input files may ask for (docs/STUDY_FORMAT.md, "Limits").
//
// Every limit guards the process against a file that is wrong rather than
// big: a study, scene, manikin or mesh file past its limit, or a parameter
// out of its range, is refused with an InputError naming the file, the line,
// the key, the limit and the value (exit status 2) before anything is built
// from it. A study raises them on purpose with its `limits:` section, or
// `--set limits.KEY=VALUE` (the only way for the limits checked while the
// study file itself is read: file_size, yaml_depth, yaml_nodes).
#pragma once

#include <cstdint>
#include <string>

namespace narrowgap {

struct InputLimits {
  // Files of YAML text: the study, an included scene, a manikin file.
  std::uint64_t file_size_bytes = 8ull << 20;  // 8 MiB; study key file_size in MiB
  int yaml_depth = 64;                         // nesting of maps and lists
  std::uint64_t yaml_nodes =
      200'000;  // nodes of one file or --set value, aliases expanded, +1 per 64 bytes of a scalar
  // The scene.
  int obstacles = 1'000;  // a run with 10,000 spheres took 2.4 GB (report and glTF), with 1,000 270 MB
  std::uint64_t mesh_file_size_bytes = 512ull << 20;  // 512 MiB a mesh file; study key mesh_file_size in MiB
  std::uint64_t mesh_triangles = 2'000'000;           // a mesh file, after triangulation
  double extent_mm = 1e6;  // every coordinate and length of the study, in [-extent, extent] (1 km)
  // Parameters whose values set the work done.
  int n1 = 1'000;
  int n2 = 10'000;
  int insertion_steps = 1'000;
  int threads = 1'024;
  int top_n = 100;
  int roll_angles = 3'600;  // (theta_max - theta_min) / theta_step + 1
};

// The ceilings a `limits:` value may be raised to: past them the arithmetic
// itself would break (squares of coordinates overflow, counts overflow int).
struct InputLimitCeilings {
  static constexpr double kExtentMm = 1e9;
  static constexpr std::uint64_t kYamlNodes = 100'000'000;
  static constexpr int kYamlDepth = 1'000;  // yaml-cpp's own recursion guard stops at 2000
};

}  // namespace narrowgap
