// The IK conformance suite: one value-parameterised GoogleTest suite that every
// IkSolver backend runs with one instantiation line and its own tolerances,
// against each reference manikin (the built-in default one when the framework
// provides it, and a small manikin built in code):
//
//   INSTANTIATE_IK_CONFORMANCE(Ceres, narrowgap::conformance::IkBackend{
//       "ceres", narrowgap::conformance::ikFactoryFromPlugin(PLUGIN_FILE), {}});
//
// Link the test with narrowgap::conformance_ik. The cases: FK-generated random
// targets (seeded) solved to tolerance, limits always held, free joints only
// moved (others bit for bit), a locked foot unmoved and only turned about z,
// warm-started 1 mm traces converging within an iteration bound, unreachable
// targets reported as such, and the obstacle potential pushing the arm away.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include "narrowgap/ik_solver.h"
#include "narrowgap/manikin/model.h"
#include "narrowgap/options.h"

namespace narrowgap::conformance {

using IkSolverFactory = std::function<std::unique_ptr<IkSolver>(const IkSetup&, const PluginOptions&)>;

// What a backend promises; the defaults are the interface's own tolerances.
struct IkTolerances {
  double position_mm = 0.1;                                       // a met position target
  double orientation_rad = 0.1 * 3.14159265358979323846 / 180.0;  // a met orientation target
  double min_success_fraction = 0.99;        // of random reachable targets from a nearby warm start
  int max_trace_iterations = 8;              // any step of a warm-started 1 mm trace
  double max_trace_median_iterations = 3.0;  // the median step of such a trace
  int problem_max_iterations = 100;          // IkProblem::max_iterations used by the cases
};

struct IkBackend {
  std::string name;  // letters, digits and '_' only (used in test names)
  IkSolverFactory factory;
  IkTolerances tolerances;
  PluginOptions options;  // handed to the factory
};

// A reference manikin with its home posture (standing, arms by the sides).
struct IkModelFixture {
  std::string name;  // letters, digits and '_' only
  std::function<std::shared_ptr<const ManikinModel>()> model;
  std::function<Eigen::VectorXd(const ManikinModel&)> home;
};

// The reference manikins of the suite.
std::vector<IkModelFixture> ikConformanceFixtures();

// The IK factory of a plugin library file (dlopen; the library stays loaded).
// Throws std::runtime_error when the file does not load, lacks the entry point,
// was built for another API major version, or is not an IK plugin.
IkSolverFactory ikFactoryFromPlugin(const std::string& file);

class IkConformance : public ::testing::TestWithParam<std::tuple<IkBackend, IkModelFixture>> {
 protected:
  void SetUp() override;

  const IkBackend& backend() const { return std::get<0>(GetParam()); }
  const IkTolerances& tolerances() const { return backend().tolerances; }
  std::unique_ptr<IkSolver> makeSolver() const;

  std::shared_ptr<const ManikinModel> model_;
  Eigen::VectorXd home_;
};

// Readable parameters in test output.
void PrintTo(const IkBackend& backend, std::ostream* os);
void PrintTo(const IkModelFixture& fixture, std::ostream* os);

std::string ikConformanceName(const ::testing::TestParamInfo<IkConformance::ParamType>& info);

// Keeps the suite's object file in a test binary that links the static library.
int ikConformanceAnchor();

}  // namespace narrowgap::conformance

#define INSTANTIATE_IK_CONFORMANCE(NAME, ...)                                                \
  namespace narrowgap::conformance {                                                         \
  [[maybe_unused]] static const int kIkConformanceAnchor##NAME = ikConformanceAnchor();      \
  INSTANTIATE_TEST_SUITE_P(NAME, IkConformance,                                              \
                           ::testing::Combine(::testing::Values(__VA_ARGS__),                \
                                              ::testing::ValuesIn(ikConformanceFixtures())), \
                           ikConformanceName);                                               \
  }                                                                                          \
  static_assert(true, "")
