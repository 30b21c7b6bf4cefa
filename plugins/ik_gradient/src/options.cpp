#include "options.h"

#include <limits>
#include <string>

namespace narrowgap::ik_gradient {
namespace {

// Every ranged option once: its key, its field and the values it accepts.
// parseOptions reads through it, Options::validate checks through it.
template <typename O, typename Visit>
void rangedOptions(O& o, Visit&& visit) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  visit("max_iterations", o.max_iterations, 1, 100000);
  visit("damping", o.damping, 1e-15, 1e3);
  visit("null_space_gain", o.null_space_gain, 0.0, 1.0);
  visit("null_space_tolerance", o.null_space_tolerance, 0.0, kInf);
  visit("max_step_rad", o.max_step_rad, 1e-6, 3.2);
  visit("max_step_mm", o.max_step_mm, 1e-6, 1e4);
  visit("balance_weight", o.balance_weight, 0.0, 1e6);
  visit("min_distance_mm", o.min_distance_mm, 1e-3, 1e3);
  visit("regularization", o.regularization, 1e-12, 1e3);
}

}  // namespace

void Options::validate() const { rangedOptions(*this, OptionRangeCheck{}); }

Options parseOptions(const PluginOptions& options) {
  Options o;
  rangedOptions(o, options.rangedReader());
  options.checkAt([&] { o.validate(); });
  options.rejectUnknown();
  return o;
}

}  // namespace narrowgap::ik_gradient
