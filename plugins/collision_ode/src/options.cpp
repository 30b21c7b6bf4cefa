#include "options.h"

#include <string>

namespace narrowgap::collision_ode {

void Options::validate(const PluginOptions& options) const {
  if (!(margin_mm >= kMinMargin_mm && margin_mm <= kMaxMargin_mm)) {
    const auto it = options.values().find("margin_mm");
    options.fail("margin_mm", "expected a value in [" + std::to_string(kMinMargin_mm) + ", " +
                                  std::to_string(kMaxMargin_mm) + "], got " +
                                  (it == options.values().end() ? std::to_string(margin_mm) : it->second.text));
  }
}

Options parseOptions(const PluginOptions& options) {
  Options o;
  o.read(options);
  o.margin_mm = options.get<double>("margin_mm", o.margin_mm);
  o.validate(options);
  options.rejectUnknown();
  return o;
}

}  // namespace narrowgap::collision_ode
