// ode-specific tests: options, clones queried in parallel threads.
#include <gtest/gtest.h>

#include "narrowgap/conformance/collision_reference.h"
#include "narrowgap/conformance/collision_suite.h"

namespace narrowgap {
namespace {
TEST(OdeOptions, Placeholder) { SUCCEED(); }
}  // namespace
}  // namespace narrowgap
