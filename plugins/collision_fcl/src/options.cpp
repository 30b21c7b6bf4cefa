#include "options.h"

namespace narrowgap::collision_fcl {

void Options::validate() const { rangedOptions(*this, OptionRangeCheck{}); }

Options parseOptions(const PluginOptions& options) {
  Options o;
  o.read(options);
  o.bvh_cache = options.get<bool>("bvh_cache", o.bvh_cache);
  rangedOptions(o, options.rangedReader());
  options.rejectUnknown();
  return o;
}

}  // namespace narrowgap::collision_fcl
