#pragma once
// Everything of the motion engine in one include.
#include "stride/body.hpp"
#include "stride/fields.hpp"
#include "stride/height_field.hpp"
#include "stride/leg_ik.hpp"
#include "stride/motion.hpp"
#include "stride/path.hpp"
#include "stride/planner.hpp"
#include "stride/result.hpp"
#include "stride/skeleton.hpp"
#include "stride/step.hpp"
#include "stride/swing_curve.hpp"
#include "stride/terrain.hpp"
