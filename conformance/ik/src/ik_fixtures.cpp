#include "narrowgap/conformance/ik_suite.h"
#include "narrowgap/conformance/ik_test_manikin.h"

namespace narrowgap::conformance {

std::vector<IkModelFixture> ikConformanceFixtures() {
  std::vector<IkModelFixture> fixtures;
  fixtures.push_back({"small", [] { return buildIkTestManikin(); },
                      [](const ManikinModel& m) { return Eigen::VectorXd(Eigen::VectorXd::Zero(m.dof())); }});
  return fixtures;
}

}  // namespace narrowgap::conformance
