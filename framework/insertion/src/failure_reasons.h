// Why a plan did not succeed, in a designer's words (HandPlan::reason).
// Private to framework/insertion/src.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "angle_search.h"

namespace narrowgap::insertion_internal {

// Why no angle gave an insertion to score: which step stopped most angles,
// with the details of one.
std::string searchFailure(const std::vector<AngleReport>& angles, std::size_t count);

// Why the best insertion did not succeed: where the hand stopped, what
// touched what, how wide the opening is there against the hand's thickness
// and breadth, how far the fingertip is from the gap.
std::string insertionFailure(AngleSearch& search, const InsertionInputs& in, const Motion& best);

}  // namespace narrowgap::insertion_internal
