#include "options.h"

namespace narrowgap::collision_fcl {

Options parseOptions(const PluginOptions& options) {
  Options o;
  o.read(options);
  o.validate();
  options.rejectUnknown();
  return o;
}

}  // namespace narrowgap::collision_fcl
