#include "stride/plane_walk.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <limits>
#include <optional>

#include "leg_ik_3d.hpp"

namespace stride {

namespace {

double side(Foot f) { return f == Foot::left ? 1.0 : -1.0; }  // +y for the left leg
std::size_t index(Foot f) { return f == Foot::left ? 0 : 1; }

// The rigid map M(s) of plane_walk.hpp: the straight frame's point (s_ref, 0) goes to `origin`, and the
// straight frame's +x to `forward`. On a straight piece every s gives the piece's own map (its start, s0), so
// two parts of the body on one straight piece take bit for bit the same map.
struct GroundMap {
  glm::dvec2 origin{0};
  double s_ref = 0;             // m
  glm::dvec2 forward{1, 0};     // unit vector of the heading
  glm::dquat turn{1, 0, 0, 0};  // the heading as a turn about +z
  double heading = 0;           // rad
  std::size_t piece = 0;        // the path piece s lies on
  bool straight = true;         // the piece has no curvature
};

// The turn about +z whose cosine and sine are `forward`, by the half-angle formulas (no trigonometry; each
// branch divides by a half-angle term of at least 1/sqrt 2). Heading 0 gives the identity exactly.
glm::dquat turn_toward(glm::dvec2 forward) {
  if (forward.x >= 0) {
    const double w = std::sqrt(0.5 * (1 + forward.x));
    return {w, 0, 0, forward.y / (2 * w)};
  }
  const double z = std::copysign(std::sqrt(0.5 * (1 - forward.x)), forward.y);
  return {forward.y / (2 * z), 0, 0, z};
}

GroundMap map_at(const GroundPath& path, double s) {
  const auto pieces = path.pieces();
  // Beyond the path's ends, the end's map (the strip goes on straight); NaN stays NaN (it finds the last piece).
  const double on_path = std::clamp(s, 0.0, path.length());
  const auto after = std::upper_bound(pieces.begin(), pieces.end(), on_path,
                                      [](double v, const PathPiece& p) { return v < p.s0; });
  const std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(after - pieces.begin() - 1, 0));
  const PathPiece& piece = pieces[i];
  if (piece.curvature == 0) {
    const double h = piece.start_heading;
    const glm::dvec2 forward{std::cos(h), std::sin(h)};
    return {piece.start, piece.s0, forward, turn_toward(forward), h, i, true};
  }
  // PathPiece::at's arc, its heading's sine and cosine taken once for the position and the map's forward.
  const double h = piece.start_heading + piece.curvature * std::min(on_path - piece.s0, piece.length);
  const glm::dvec2 forward{std::cos(h), std::sin(h)};
  const glm::dvec2 offset{forward.y - std::sin(piece.start_heading),
                          std::cos(piece.start_heading) - forward.x};
  return {piece.start + offset / piece.curvature, on_path, forward, turn_toward(forward), h, i, false};
}

glm::dvec3 apply(const GroundMap& m, glm::dvec3 p) {
  const double along = p.x - m.s_ref;
  return {m.origin.x + m.forward.x * along - m.forward.y * p.y,
          m.origin.y + m.forward.y * along + m.forward.x * p.y, p.z};
}

// A swing foot's map: M(sigma)'s point on the path, but the heading of arc length `heading_s` (see
// swing_heading_share), turned about that point: p -> path.at(sigma) + R(heading(heading_s)) (x - sigma, y).
// Where both lie on one straight piece it is M(sigma) itself, bit for bit. Otherwise it is no map of the path,
// and `piece` says so (mixed_piece: same_map never takes it for the pelvis's).
constexpr std::size_t mixed_piece = std::numeric_limits<std::size_t>::max();
GroundMap swing_map(const GroundPath& path, double sigma, double heading_s) {
  const GroundMap at = map_at(path, sigma);
  if (heading_s == sigma) return at;
  const GroundMap turned = map_at(path, heading_s);
  if (at.straight && turned.straight && at.piece == turned.piece) return at;
  const glm::dvec3 point = apply(at, {sigma, 0, 0});  // M(sigma) of the straight frame's (sigma, 0)
  return {{point.x, point.y}, sigma, turned.forward, turned.turn, turned.heading, mixed_piece, false};
}

// Two maps that are the same rigid motion: the same straight piece, or the same point of an arc.
bool same_map(const GroundMap& a, const GroundMap& b) {
  return a.piece == b.piece && a.piece != mixed_piece && (a.straight || a.s_ref == b.s_ref);
}

// The ankle's x in the straight walk, as skeleton.cpp's foot_target finds it (the sagittal engine's).
double straight_ankle_x(const Body& body, const Frame& f, Foot foot) {
  const LegAngles& a = f.leg(foot);
  return f.pelvis.x + body.geometry.thigh * std::sin(a.hip) + body.geometry.shank * std::sin(a.hip - a.knee);
}

bool standing(const Frame& f, Foot foot) { return f.contact(foot) != Contact::none; }

// The footstep a foot stands on at time t: its last one set down at or before t (footsteps are in time
// order); nothing before its first.
const Footstep* foothold_at(const Motion& m, Foot foot, double t) {
  constexpr double rounding = 1e-9;  // s: a frame at a landing time may be a rounding earlier
  const auto after = std::upper_bound(m.footsteps.begin(), m.footsteps.end(), t + rounding,
                                      [](double v, const Footstep& s) { return v < s.time; });
  for (auto i = after; i != m.footsteps.begin();) {
    --i;
    if (i->foot == foot) return &*i;
  }
  return nullptr;
}

// The foot's next footstep after `from` (a pointer into m.footsteps), or nothing.
const Footstep* next_foothold(const Motion& m, const Footstep* from) {
  for (auto i = m.footsteps.begin() + (from - m.footsteps.data()) + 1; i != m.footsteps.end(); ++i) {
    if (i->foot == from->foot) return &*i;
  }
  return nullptr;
}

// The arc length a standing foot's map is taken at: its foothold's x (its own ankle x before any foothold).
double standing_s(const Body& body, const Motion& m, const Frame& f, Foot foot) {
  const Footstep* hold = foothold_at(m, foot, f.time);
  return hold ? hold->hold.x : straight_ankle_x(body, f, foot);
}

// Where a foot stands in the straight walk: its ankle's x (the arc length), its side offset y and the ground
// height under it (Footstep::hold).
struct Stand {
  double s = 0, y = 0, height = 0;
};

// The frame at or just before time t (the one footholds_on_path reads the ankle's side offset from).
const Frame& frame_at(const Motion& m, double t) {
  const auto after = std::upper_bound(m.frames.begin(), m.frames.end(), t + 1e-9,
                                      [](double v, const Frame& f) { return v < f.time; });
  return after == m.frames.begin() ? *after : *(after - 1);
}

Stand stand_on(const Motion& m, const Footstep& step) {
  const double inset = frame_at(m, step.time).ankle_inset;
  return {step.hold.x, side(step.foot) * (0.5 * m.body.geometry.hip_width - inset), step.hold.height};
}

// How far a swing foot's heading has turned from its lift-off foothold's toward its landing one's, for its
// share u of the way between them: at a rate growing from 0 over the first tenth of the way (u^2 / (2 a (1 -
// a)), a = 0.1), then evenly, and slowing to 0 over the last tenth, so it starts and ends turning at rate 0.
// A choice: turning with the share itself (as the position does) turned the foot at its full rate from the
// first frame after lift-off, about the path point beside the ankle, while the toe tip, 0.2 m ahead of it,
// was still within 1 mm of the ground: on an arc of radius r the toe swept sideways by (its lead) / r of the
// ankle's move in that frame, 1.1 mm at 60 fps at the smallest radius, on top of the gait's own (the file's
// near-surface move, issue 14 item 7: 2.15 mm on the random paths). The same at landing, for the heel; the
// toe is within 1 mm for a frame or two, under 3 % of the way. The price: in mid-swing the heading lags the
// path's at sigma by up to 0.044 of the stride's turn (1.8 degrees at the turning limit) and turns 1.11 times
// as fast; the feet's least gap at the smallest radius went from 96.8 to 95.9 mm (human gait; smoothstep,
// lagging up to 0.1 of the turn, took the paper gait's to 157 mm of its straight 180, beyond the 1.5 cm
// plane_walk_test allows).
double swing_heading_share(double u) {
  constexpr double a = 0.1;
  if (u > 0.5) return 1 - swing_heading_share(1 - u);
  if (u < a) return u * u / (2 * a * (1 - a));
  return (u - 0.5 * a) / (1 - a);
}

// How a foot is placed in frame k: the arc length whose map it takes, and the footholds it stands on (one,
// `from`, while it stands; lift-off and landing while it swings, with its share of the way between them).
struct FootPlacement {
  double s = 0;
  double heading_s = 0;  // the arc length whose heading it takes (s but for a swing, swing_heading_share)
  std::optional<Stand> from, to;
  double share = 0;  // 0 at lift-off, 1 at landing
};

// The arc length whose map a foot takes in frame k: its foothold's while it stands; while it swings, sigma
// going from the lift-off foothold's x to the landing foothold's x in proportion to the ankle's straight x
// between its values in the last frame standing before and the first frame standing after (by time where
// the ankle does not move forward). A swing that has not landed within the frames (a walk still being built)
// goes to the foot's next footstep, or moves with the ankle when there is none.
FootPlacement foot_placement(const Body& body, const Motion& m, std::size_t k, Foot foot) {
  const std::vector<Frame>& frames = m.frames;
  const Frame& f = frames[k];
  const auto stand_at = [&](const Frame& g) -> std::optional<Stand> {
    if (const Footstep* hold = foothold_at(m, foot, g.time)) return stand_on(m, *hold);
    return std::nullopt;
  };
  if (standing(f, foot)) {
    const double s = standing_s(body, m, f, foot);
    return {s, s, stand_at(f), std::nullopt, 0};
  }
  std::size_t lift = k, land = k;
  while (lift > 0 && !standing(frames[lift], foot)) --lift;
  while (land + 1 < frames.size() && !standing(frames[land], foot)) ++land;
  const double x = straight_ankle_x(body, f, foot), x_a = straight_ankle_x(body, frames[lift], foot);
  const Footstep* from = standing(frames[lift], foot) ? foothold_at(m, foot, frames[lift].time) : nullptr;
  const double s_a = from ? from->hold.x : x_a;
  FootPlacement placed;
  if (from) placed.from = stand_on(m, *from);
  double x_b = 0, s_b = 0, t_b = 0;
  if (standing(frames[land], foot)) {
    x_b = straight_ankle_x(body, frames[land], foot);
    s_b = standing_s(body, m, frames[land], foot);
    t_b = frames[land].time;
    placed.to = stand_at(frames[land]);
  } else if (const Footstep* to = from ? next_foothold(m, from) : nullptr) {
    x_b = s_b = to->hold.x;
    t_b = to->time;
    placed.to = stand_on(m, *to);
  } else {
    placed.s = placed.heading_s = s_a + (x - x_a);
    placed.to = placed.from;
    return placed;
  }
  const double span = x_b - x_a, duration = t_b - frames[lift].time;
  const double share = span > 1e-9        ? (x - x_a) / span
                       : duration > 1e-12 ? (f.time - frames[lift].time) / duration
                                          : 1.0;
  placed.share = std::clamp(share, 0.0, 1.0);
  placed.s = s_a + placed.share * (s_b - s_a);
  placed.heading_s = s_a + swing_heading_share(placed.share) * (s_b - s_a);
  return placed;
}

glm::dvec3 hip_of(const Body& body, const SkeletonPose& pose, Foot foot) {
  return pose.pelvis + pose.pelvis_rotation * glm::dvec3{0, side(foot) * 0.5 * body.geometry.hip_width, 0};
}

// How far the pelvis must come down so the hip-ankle distance is at most `length`: 0 when it is, or when no
// height would do (the ankle further across than `length`).
double drop_to_length(double length, glm::dvec3 hip, glm::dvec3 ankle) {
  const glm::dvec3 d = ankle - hip;
  const double across = d.x * d.x + d.y * d.y;
  if (across >= length * length) return 0;
  return std::max(0.0, -d.z - std::sqrt(length * length - across));
}

// How far the pelvis comes down for the legs laid onto the path, from what the non-rigid legs need:
// `to_straight` the most any needs to be no longer than in the straight walk, `to_reach` the most any needs
// to reach its ankle at all (skeleton.cpp's pelvis_drop rule; more only where the first cannot be had, the
// ankle further across than the straight length). A choice: with the reach alone the outer knee went
// straight where the gait kept it bent and snapped bent again as the pelvis moved on (11 mm of knee in one
// frame at 240 fps, not shrinking with the frame time); held to its straight length, the leg that sets the
// drop keeps the straight walk's knee exactly. Left: the drop starts at a finite rate where a foot enters an
// arc, and a leg the gait holds straight (the paper gait's stance) lowered at a finite rate bends as the
// square root of the drop: a knee kink of up to 12 mm in one frame at 60 fps, shrinking only as the root of
// the frame time (4 mm at 960 fps). Easing the drop in (a parabola over its first 2 or 10 mm) made it worse:
// the leg that sets the drop then runs into its full reach. Curvature that starts smoothly (clothoids) would
// remove it.
double pelvis_drop_for(double to_straight, double to_reach) { return std::max(to_straight, to_reach); }

// ---- Feet on a height field ------------------------------------------------------------------------------
// The straight walk stands each foot on the profile under the path's centre line; a foot stands beside it, so
// across a cross-slope its ground is higher or lower, and tilted. Each foothold gets one rigid correction
// p -> turn p + shift (plane frame), constant while the foot stands on it (so the foot cannot slide): the turn
// takes the profile's normal there (its slope along the heading) to the field's normal under the foot, about
// the point under the ankle, and the shift lifts that point onto the field, and further where the field
// under the sole (sole_samples points from heel to toe, flat) would be above it (a crease under the foot).
// A swing foot's correction goes from its lift-off foothold's to its landing one's with its share of the way
// (turn by slerp, shift linearly), so it has no jump at either end.

struct FootCorrection {
  glm::dquat turn{1, 0, 0, 0};
  glm::dvec3 pivot{0};  // the point the turn is about: under the foothold's ankle, on the profile, plane, m
  glm::dvec3 lift{0};   // the move after the turn, plane, m (upward)
  bool identity() const { return turn == glm::dquat{1, 0, 0, 0} && lift == glm::dvec3{0}; }
  glm::dvec3 operator()(glm::dvec3 p) const { return pivot + turn * (p - pivot) + lift; }
};

// The shortest turn taking unit vector a to unit vector b (never opposite here: both point up).
glm::dquat turn_between(glm::dvec3 a, glm::dvec3 b) {
  return glm::normalize(glm::dquat{1 + glm::dot(a, b), glm::cross(a, b)});
}

// The profile's slope (dz/ds) at arc length s: of the segment s is on.
double profile_slope(const Terrain& profile, double s) {
  const auto segments = profile.segments();
  auto at = std::lower_bound(segments.begin(), segments.end(), s,
                             [](const TerrainSegment& segment, double v) { return segment.x1 < v; });
  if (at == segments.end()) --at;
  return at->x1 > at->x0 ? (at->z1 - at->z0) / (at->x1 - at->x0) : 0.0;
}

constexpr int sole_samples = 9;

FootCorrection correction_for(const Body& body, const GroundPath& path, const PathTerrain& ground,
                              const Stand& stand) {
  const HeightField& field = *ground.field();
  const GroundMap m = map_at(path, stand.s);
  const double slope = profile_slope(ground.profile(), stand.s);
  const glm::dvec3 under_ankle = apply(m, {stand.s, stand.y, stand.height});
  const glm::dvec3 profile_normal =
      glm::normalize(glm::dvec3{-slope * m.forward.x, -slope * m.forward.y, 1.0});
  FootCorrection c;
  c.turn = turn_between(profile_normal, field.normal_at({under_ankle.x, under_ankle.y}));
  c.pivot = under_ankle;
  c.lift.z = field.height_at({under_ankle.x, under_ankle.y}) - stand.height;
  double below = 0;
  const BodyGeometry& g = body.geometry;
  for (int i = 0; i < sole_samples; ++i) {
    const double x = -g.heel_length + (g.heel_length + g.toe_length) * i / (sole_samples - 1.0);
    const glm::dvec3 sole = c(apply(m, {stand.s + x, stand.y, stand.height + slope * x}));
    below = std::max(below, field.height_at({sole.x, sole.y}) - sole.z);
  }
  c.lift.z += below;
  return c;
}

// A choice: the turn about a pivot going from one foothold's to the other's. Blending the turn (about the
// plane's origin) and the shift that undid it at each foothold instead put the turn's pivot wherever the
// two shifts' mean put it: metres away where the plane's origin is far from the path, so a tilt twisting
// between two footholds (a field rolling every 3-5 m) moved a swing foot by the chord-versus-arc error of
// the turn times that distance, sinking a sole 5-31 mm into the field on 5 of 24 random rolling fields.
FootCorrection blend(const FootCorrection& a, const FootCorrection& b, double share) {
  return {glm::slerp(a.turn, b.turn, share), a.pivot + share * (b.pivot - a.pivot),
          a.lift + share * (b.lift - a.lift)};
}

// The correction of a foot placed as `placed` (identity without a height field).
FootCorrection foot_correction(const Body& body, const GroundPath& path, const PathTerrain* ground,
                               const FootPlacement& placed) {
  if (!ground || !ground->field() || !placed.from) return {};
  const FootCorrection from = correction_for(body, path, *ground, *placed.from);
  if (!placed.to) return from;
  return blend(from, correction_for(body, path, *ground, *placed.to), placed.share);
}

// Where a foot goes in the plane: its ankle, the sole's world orientation, and the direction it faces (the
// knee bends toward it).
struct FootTarget {
  glm::dvec3 ankle{0};
  glm::dquat sole{1, 0, 0, 0};
  glm::dvec3 forward{1, 0, 0};
};

// A leg of the straight pose: hip and ankle (skeleton_points' sums, without the foot's points) and the sole's
// world orientation.
struct StraightLeg {
  glm::dvec3 hip{0}, ankle{0};
  glm::dquat sole{1, 0, 0, 0};
};
StraightLeg straight_leg(const Body& body, const SkeletonPose& pose, Foot foot) {
  const LegRotations& r = pose.leg(foot);
  const glm::dquat thigh = pose.pelvis_rotation * r.hip, shank = thigh * r.knee;
  const glm::dvec3 hip = hip_of(body, pose, foot),
                   knee = hip + thigh * glm::dvec3{0, 0, -body.geometry.thigh};
  return {hip, knee + shank * glm::dvec3{0, 0, -body.geometry.shank}, shank * r.ankle};
}

struct LaidPose {
  SkeletonPose pose;
  double drop = 0;  // m below skeleton_pose's pelvis
};

LaidPose lay_pose(const Body& body, const Motion& motion, std::size_t k, const GroundPath& path,
                  const PathTerrain* ground) {
  const Frame& f = motion.frames[k];
  const SkeletonPose straight = skeleton_pose(body, f);
  const GroundMap pelvis_map = map_at(path, f.pelvis.x);
  const FootPlacement placed[2] = {foot_placement(body, motion, k, Foot::left),
                                   foot_placement(body, motion, k, Foot::right)};
  const GroundMap foot_maps[2] = {swing_map(path, placed[0].s, placed[0].heading_s),
                                  swing_map(path, placed[1].s, placed[1].heading_s)};
  const FootCorrection corrections[2] = {foot_correction(body, path, ground, placed[0]),
                                         foot_correction(body, path, ground, placed[1])};
  LaidPose laid{straight, 0};
  SkeletonPose& pose = laid.pose;
  pose.pelvis = apply(pelvis_map, straight.pelvis);
  // The trunk is relative to the pelvis: it turns with it.
  pose.pelvis_rotation = pelvis_map.turn * straight.pelvis_rotation;
  const bool rigid[2] = {same_map(pelvis_map, foot_maps[0]) && corrections[0].identity(),
                         same_map(pelvis_map, foot_maps[1]) && corrections[1].identity()};
  if (rigid[0] && rigid[1]) return laid;  // the whole body on one straight piece: moved as it is

  const StraightLeg legs[2] = {straight_leg(body, straight, Foot::left),
                               straight_leg(body, straight, Foot::right)};
  FootTarget targets[2];
  for (Foot foot : {Foot::left, Foot::right}) {
    const GroundMap& m = foot_maps[index(foot)];
    const StraightLeg& l = legs[index(foot)];
    const FootCorrection& c = corrections[index(foot)];
    targets[index(foot)] = {c(apply(m, l.ankle)), c.turn * m.turn * l.sole, {m.forward.x, m.forward.y, 0}};
  }
  double to_straight = 0, to_reach = 0;
  const double reach = body.leg_length();
  for (Foot foot : {Foot::left, Foot::right}) {
    if (!rigid[index(foot)]) {
      const double straight_length = glm::length(legs[index(foot)].ankle - legs[index(foot)].hip);
      const glm::dvec3 hip = hip_of(body, pose, foot), ankle = targets[index(foot)].ankle;
      to_straight = std::max(to_straight, drop_to_length(std::min(straight_length, reach), hip, ankle));
      to_reach = std::max(to_reach, drop_to_length(reach, hip, ankle));
    }
  }
  laid.drop = pelvis_drop_for(to_straight, to_reach);
  pose.pelvis.z -= laid.drop;
  for (Foot foot : {Foot::left, Foot::right}) {
    if (rigid[index(foot)] && laid.drop == 0) continue;  // the straight leg, turned with the pelvis
    const FootTarget& target = targets[index(foot)];
    const detail::LegSolution leg =
        detail::solve_leg_3d(body, hip_of(body, pose, foot), target.ankle, target.forward);
    LegRotations& r = foot == Foot::left ? pose.left : pose.right;
    r.hip = glm::inverse(pose.pelvis_rotation) * leg.thigh;
    r.knee = about_lateral(leg.knee);
    r.ankle = glm::inverse(leg.thigh * r.knee) * target.sole;
    // r.toe: the toe's rotation relative to the foot, as in the straight walk.
  }
  return laid;
}

}  // namespace

double min_corner_radius(double step_length) {
  if (!std::isfinite(step_length) || step_length < 0) return std::numeric_limits<double>::quiet_NaN();
  return 2 * step_length / max_turn_per_step;
}

glm::dvec3 point_on_path(const GroundPath& path, glm::dvec3 straight) {
  return apply(map_at(path, straight.x), straight);
}

SkeletonPose pose_on_path(const Body& body, const Motion& motion, std::size_t k, const GroundPath& path) {
  return lay_pose(body, motion, k, path, nullptr).pose;
}

SkeletonPose pose_on_path(const Body& body, const Motion& motion, std::size_t k, const PathTerrain& ground) {
  return lay_pose(body, motion, k, ground.path(), &ground).pose;
}

double path_pelvis_drop(const Body& body, const Motion& motion, std::size_t k, const GroundPath& path) {
  return lay_pose(body, motion, k, path, nullptr).drop;
}

double path_pelvis_drop(const Body& body, const Motion& motion, std::size_t k, const PathTerrain& ground) {
  return lay_pose(body, motion, k, ground.path(), &ground).drop;
}

std::vector<PlaneFoothold> footholds_on_path(const Motion& motion, const GroundPath& path) {
  std::vector<PlaneFoothold> out;
  out.reserve(motion.footsteps.size());
  const BodyGeometry& g = motion.body.geometry;
  for (const Footstep& step : motion.footsteps) {
    // The frame at the footstep's time gives the ankle's side offset (the human gait's inset).
    const auto after = std::upper_bound(motion.frames.begin(), motion.frames.end(), step.time + 1e-9,
                                        [](double v, const Frame& f) { return v < f.time; });
    const double inset =
        motion.frames.empty() ? 0.0 : (after == motion.frames.begin() ? after : after - 1)->ankle_inset;
    const glm::dvec3 straight{step.hold.x, side(step.foot) * (0.5 * g.hip_width - inset),
                              step.hold.height + g.ankle_height};
    const GroundMap m = map_at(path, step.hold.x);
    out.push_back({step.foot, apply(m, straight), m.heading, step.time});
  }
  return out;
}

}  // namespace stride
