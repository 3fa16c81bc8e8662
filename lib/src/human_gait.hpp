#pragma once
// The human gait's sagittal changes to a paper step's pose (internal to stride::motion; step.hpp's
// HumanOverlay and with_human_gait are the public side). human_gait.cpp has the rules and their sources.

#include "stride/result.hpp"
#include "stride/step.hpp"

namespace stride::detail {

// Turns the paper's pose at (phase, s) into the human gait's, before the legs are solved: the pelvis offset,
// the landing foot's heel or forefoot rocker, the standing trailing heel rising as far as the moved pelvis
// needs, the swing foot lifted in initial swing and pitched toe-down as it passes. Fails (unreachable) when
// the trailing leg cannot reach the moved pelvis even with its heel fully raised.
Status apply_human_overlay(const Body& body, const StepGeometry& g, Phase phase, double s, StepPose& pose);

// The human gait's values at keyframe 1 (where steps join): the start phase ramps them in from standing, the
// stop ramps them out.
HumanJoin human_keyframe1_join(bool with_terrain);

}  // namespace stride::detail
