#include "options.h"

namespace narrowgap::collision_fcl {

Options parseOptions(const PluginOptions& options) {
  const Options defaults;
  Options o;
  o.broadphase = options.get<bool>("broadphase", defaults.broadphase);
  o.solid_meshes = options.get<bool>("solid_meshes", defaults.solid_meshes);
  o.validate(options);
  options.rejectUnknown();
  return o;
}

}  // namespace narrowgap::collision_fcl
