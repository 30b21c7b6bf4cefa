#include "options.h"

namespace narrowgap::collision_ode {

void Options::validate() const { checkOptionRange("margin_mm", margin_mm, kMinMargin_mm, kMaxMargin_mm); }

Options parseOptions(const PluginOptions& options) {
  Options o;
  o.read(options);
  o.margin_mm = options.getInRange("margin_mm", o.margin_mm, Options::kMinMargin_mm, Options::kMaxMargin_mm);
  options.rejectUnknown();
  return o;
}

}  // namespace narrowgap::collision_ode
