// Section 4.2's last paragraphs for one of the best insertions: trimmed at
// its first contact, then dragged deeper and settled. Private to
// framework/insertion/src.
#pragma once

#include "angle_search.h"

namespace narrowgap::insertion_internal {

// Removes every configuration from the first one in collision to the end,
// then drags the fingertip on toward p_N with collision avoidance on, to
// (1) keep the clearance and (2) go as deep as possible.
Motion trimAndImprove(AngleSearch& search, const InsertionInputs& in, const AngleCandidate& c);

// The motion's balance, soles and (with stance.floor) the floor, checked at
// every configuration (Motion's goal_balance_mm, least_balance_mm,
// balance_margin_mm, sole_lift_mm, floor_lowest_mm, floor_shape, floor_index).
void checkStance(const ManikinModel& model, const Stance& stance, Motion& m);

}  // namespace narrowgap::insertion_internal
