#pragma once
// A straight walk laid onto a path in the ground plane (issue 14): the walk is synthesised as today along the
// path's arc length s (the planner and the gait stay one-dimensional, the terrain is the PathTerrain's
// profile), and each frame is then bent onto the path.
//
// Frames. The straight frame is skeleton.hpp's engine frame made 3D: x = arc length s along the path, y to the
// walker's left of it, z up. The plane is the engine frame 3D of the path's waypoints: x, y the ground plane
// (path.hpp), z up. Heights are kept: z in the plane is z in the straight frame.
//
// The rigid map M(s) of arc length s takes a point (x, y, z) of the straight frame to
//     path.at(s).position + R(heading(s)) (x - s, y),  at height z,
// a turn about +z and a move: near arc length s the straight walk is laid along the path's tangent there.
// On a straight piece every s gives the same map (the piece's), and beyond the path's ends M is that of the
// end (the strip goes on straight, as PathTerrain's does). Which map each part of the body takes:
// - the pelvis and everything above it: M(pelvis x), so the pelvis turns with the path;
// - a standing foot, from its landing until it lifts: ONE map, M(s_f), s_f its foothold's x, for all its
//   points, so a foot that does not move in the straight walk does not move in the plane (no slide, in heel
//   rise and toe roll alike), and its heading is the path's at its foothold;
// - a swing foot: M(sigma), sigma going from its lift-off foothold's s to its landing foothold's s in
//   proportion to its ankle's straight x between its values at lift-off and at landing (so there is no jump
//   at either end, and the ankle stays near the path's tangent at sigma); its heading is the path's at an arc
//   length that goes the same way but starts and ends at rate 0 (swing_heading_share in plane_walk.cpp), the
//   foot turned about the path point at sigma, so the toe tip does not sweep sideways while it is still on
//   the ground after lift-off, nor the heel before landing (in mid-swing the heading lags the path's by up to
//   1.8 degrees at the turning limit);
// - each leg is solved again by the 3D two-link IK from the mapped hip to the mapped ankle (knee bending
//   toward the foot's heading), the foot's orientation given (its straight pitch, turned to its heading) and
//   the toe's rotation relative to the foot kept. Where a foot's map is the pelvis's (both on one straight
//   piece) the straight leg is kept as it is, turned with the pelvis: exact, and as cheap as skeleton_pose.
//   The outer foot's track is longer by about 1 + w k (w the foot's offset from the path, k the curvature),
//   so its leg would have to be longer than in the straight walk: the whole pelvis is lowered just enough
//   that no leg is longer than it was in the straight walk (path_pelvis_drop below; up to 7 mm in the human
//   gait and 11 mm in the paper gait at the smallest radius). Lowering only as far as a leg's full reach (as
//   skeleton.cpp's pelvis_drop does) would let the outer knee go straight where the gait keeps it bent and
//   snap bent again, at a speed that does not shrink with the frame rate; this way the leg that sets the drop
//   keeps the straight walk's knee angle exactly and the other one bends a little more.
//
// The turning limit. A foot's heading turns, from one of its footholds to its next one (a stride, two steps
// of arc length), by the path's heading change over that arc: at most 2 L / r for steps up to L long on arcs of
// radius r. max_turn_per_step bounds it: 40 degrees, the middle of the 30-45 degrees a turning step turns the
// swing foot in people. The hip turns less than half of it against the pelvis (the pelvis follows the path at
// its own s, under a step behind or ahead of each foot): at most 17 degrees with the human gait's 4 degrees of
// pelvis rotation at the smallest radius (tests/motion/plane_walk_test.cpp), under half the hip's 45 degrees
// of internal and external rotation, so the leg stays in a comfortable range.
//
// Over a height field (a PathTerrain with field(), the overloads taking a PathTerrain): the straight walk stands
// each foot on the profile under the path's centre line, but a foot stands beside it, where across a
// cross-slope the ground is higher or lower and tilted. Each foothold gets one rigid correction (plane frame),
// constant from landing to lift-off so the foot still cannot slide: a turn about the point under its ankle
// taking the profile's normal there to the field's normal under the foot (the roll across the slope, and the
// pitch where the field's slope along the foot differs from the profile's), and a lift putting that point on
// the field, raised further where the field under the flat sole (nine points from heel to toe) would be above
// it. A swing foot's correction goes from its lift-off foothold's to its landing one's with the same share as
// sigma (turn by slerp, lift linearly). The legs are solved again to the corrected feet, and the pelvis drop
// rule above keeps them no longer than in the straight walk (the downhill foot is lowered: the pelvis comes
// down with it). Without a field the PathTerrain overloads are the GroundPath ones.
//
// A corner sharper than min_corner_radius (or a sharp corner, radius 0): the feet turn more than the limit per
// stride, nothing else breaks (no NaN): the maps stay rigid, a standing foot still stands still, but at a
// sharp corner the swing foot's map jumps where sigma passes the corner (the foot is moved and turned at once,
// in one frame), the hips turn further, and the inner foot's track can fold back on itself. World readers
// refuse such paths with min_corner_radius.

#include <cstddef>
#include <glm/vec3.hpp>
#include <vector>

#include "stride/body.hpp"
#include "stride/motion.hpp"
#include "stride/path.hpp"
#include "stride/path_terrain.hpp"
#include "stride/skeleton.hpp"

namespace stride {

// The turning limit: how far a foot's heading may turn from one of its footholds to the next (see above).
inline constexpr double max_turn_per_step = 40 * degrees;  // rad

// The smallest corner radius a walk whose steps are up to `step_length` long can follow within that limit:
// 2 step_length / max_turn_per_step, m (1.86 m for 0.65 m steps). Non-finite or negative step lengths give
// NaN.
double min_corner_radius(double step_length);

// A point of the straight walk's frame (x = arc length s along the path, y left of it, z up) in the plane
// (engine frame 3D: x, y the ground plane of the path's waypoints, z up): M(straight.x)(straight).
glm::dvec3 point_on_path(const GroundPath& path, glm::dvec3 straight);

// The frame's pose laid onto the path (see above): pelvis position in the plane, pelvis_rotation including the
// path's heading (a turn about +z), each leg solved again so each foot lies exactly where its map puts it. On a
// straight path along +x from (0, 0) this equals skeleton_pose(body, motion.frames[k]); on any straight path it
// is that pose moved rigidly. k must index motion.frames; the body is the one the walk was made with
// (motion.body). Checks nothing more: non-finite frame values give non-finite rotations. A swing frame's pose
// depends on the frames after it (where that swing lands): in a walk still being built (LiveWalker) the last
// frames' swing foot, whose landing is not in the frames yet, moves with its ankle from lift-off, and those
// frames get their final pose once the next step is added. Cost: about 2.3 skeleton_pose where a leg is
// solved again (on arcs), 1.35 on straight pieces (stride_bench --benchmark_filter=Poses).
SkeletonPose pose_on_path(const Body& body, const Motion& motion, std::size_t k, const GroundPath& path);

// The same over a PathTerrain: over a height field each foot stands on the field (see above); otherwise
// pose_on_path(body, motion, k, ground.path()).
SkeletonPose pose_on_path(const Body& body, const Motion& motion, std::size_t k, const PathTerrain& ground);

// How far pose_on_path lowers the pelvis below skeleton_pose's so no leg is longer than in the straight walk,
// m (0 on any straight piece without a height field).
double path_pelvis_drop(const Body& body, const Motion& motion, std::size_t k, const GroundPath& path);
double path_pelvis_drop(const Body& body, const Motion& motion, std::size_t k, const PathTerrain& ground);

// A foothold laid onto the path: where the foot stands flat on it.
struct PlaneFoothold {
  Foot foot = Foot::left;
  glm::dvec3 ankle{0};  // the ankle with the foot flat on the foothold, plane (engine frame 3D), m
  double heading = 0;   // the foot's heading, rad from +x toward +y: the path's at the foothold's x
  double time = 0;      // s when the foot is set down (Footstep::time)
};
// One per Motion::footsteps entry, in the same order. The ankle's side offset is that of the walk's frames
// (the human gait's ankle_inset), taken from the frame at the footstep's time.
std::vector<PlaneFoothold> footholds_on_path(const Motion& motion, const GroundPath& path);

}  // namespace stride
