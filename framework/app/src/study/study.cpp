#include "narrowgap/study/study.h"

namespace narrowgap {

SourceLocation Study::where(const std::string& dotted_key) const {
  if (const auto it = locations.find(dotted_key); it != locations.end()) return it->second;
  const bool in_scene_file = !scene_file.empty() && dotted_key.rfind("scene.obstacles", 0) == 0;
  return {in_scene_file ? scene_file.string() : file.string(), 0};
}

}  // namespace narrowgap
