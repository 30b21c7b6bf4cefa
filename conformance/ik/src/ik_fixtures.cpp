#include "narrowgap/conformance/ik_suite.h"
#include "narrowgap/conformance/ik_test_manikin.h"
#include "narrowgap/manikin/builder.h"

namespace narrowgap::conformance {

std::vector<IkModelFixture> ikConformanceFixtures() {
  std::vector<IkModelFixture> fixtures;
  // The canonical reference: the built-in manikin of a 50th-percentile man.
  fixtures.push_back({"default1755", [] { return buildDefaultManikin(1755.0); },
                      [](const ManikinModel& m) { return standingConfiguration(m, Eigen::Vector2d::Zero(), 0.0); }});
  fixtures.push_back({"small", [] { return buildIkTestManikin(); },
                      [](const ManikinModel& m) { return Eigen::VectorXd(Eigen::VectorXd::Zero(m.dof())); }});
  return fixtures;
}

}  // namespace narrowgap::conformance
