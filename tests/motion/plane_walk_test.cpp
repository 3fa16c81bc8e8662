// A straight walk laid onto a path in the ground plane (plane_walk.hpp), judged through forward kinematics of
// the laid poses (skeleton_points): on straight paths the straight walk moved rigidly; round corners of 90 and
// 180 degrees either way at the minimum radius and larger, on 200 seeded random paths with corners of 30-180
// degrees, in both gaits, and on stairs before and after a landing that turns: standing feet that do not
// move, soles that do not sink into the PathTerrain, feet that keep apart, a pelvis near the path, headings
// within the turning limit, bones of the body's lengths, knees that bend forward, footholds that agree with
// the poses.
#include "stride/plane_walk.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "gait_measures.hpp"
#include "stride/stride.hpp"
#include "walk_checks.hpp"

namespace stride {
namespace {

using glm::dvec2;
using glm::dvec3;
using F = TerrainFeature;
constexpr double pi = std::numbers::pi;

GroundPath path_of(const std::vector<dvec2>& points, double radius) {
  auto path = GroundPath::from_waypoints(points, radius);
  EXPECT_TRUE(path.ok()) << (path.ok() ? "" : path.error().message);
  return std::move(path).value();
}

// A level walk of evenly spaced footholds `step` apart from 0.5 m to about `length` - 0.5 m.
Motion level_walk(double length, Gait gait, double step = 0.65, double fps = 60) {
  const Body body;
  const Terrain terrain = Terrain::from_features(std::vector{F::flat(length)}).value();
  std::vector<double> holds;
  for (double x = 0.5; x <= length - 0.5; x += step) holds.push_back(x);
  WalkOptions options;
  options.gait = gait;
  options.fps = fps;
  return walk(terrain, body, holds, options).value();
}

SkeletonPoints laid_points(const Motion& m, std::size_t k, const GroundPath& path) {
  return skeleton_points(m.body, pose_on_path(m.body, m, k, path));
}
SkeletonPoints straight_points(const Motion& m, std::size_t k) {
  return skeleton_points(m.body, skeleton_pose(m.body, m.frames[k]));
}

// Every point of both legs, for comparisons.
std::vector<dvec3> all_points(const SkeletonPoints& p) {
  std::vector<dvec3> out;
  for (const LegPoints3* l : {&p.left, &p.right})
    for (dvec3 q : {l->hip, l->knee, l->ankle, l->heel, l->ball, l->toe}) out.push_back(q);
  return out;
}

// The closest distance between segments [p0, p1] and [q0, q1] (Ericson, Real-Time Collision Detection 5.1.9).
double segment_distance(dvec3 p0, dvec3 p1, dvec3 q0, dvec3 q1) {
  const dvec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
  double s = 0, t = 0;
  if (a <= 1e-18 && e <= 1e-18) return glm::length(r);
  if (a <= 1e-18) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = glm::dot(d1, r);
    if (e <= 1e-18) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = glm::dot(d1, d2), denom = a * e - b * b;
      s = denom > 1e-18 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0, s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return glm::length((p0 + s * d1) - (q0 + t * d2));
}

// The gap between the two feet: the 3D distance between their soles' centre lines (heel to ball to toe tip,
// segment to segment). The engine's foot is a line; a sole outline of width W is W nearer. The straight human
// walk puts the ankles 10 cm apart, so with the skin's foot (9.2 cm wide at the ball, x3d/src/figure.cpp) the
// outlines are under 1 cm apart walking straight already: what the bend must not do is bring the lines much
// closer than the straight walk does, or near each other at all (checked: 3 cm, and at most 1.5 cm closer than
// straight).
double feet_gap(const SkeletonPoints& p) {
  double gap = 1e9;
  const dvec3 l[3] = {p.left.heel, p.left.ball, p.left.toe}, r[3] = {p.right.heel, p.right.ball, p.right.toe};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) gap = std::min(gap, segment_distance(l[i], l[i + 1], r[j], r[j + 1]));
  return gap;
}

// The foot's heading from its points: heel to ball, seen from above.
double foot_heading(const LegPoints3& l) { return std::atan2(l.ball.y - l.heel.y, l.ball.x - l.heel.x); }
double wrapped(double a) { return std::remainder(a, 2 * pi); }

// What the laid walk does, worst values over every frame.
struct PlaneWalkMeasures {
  double slide = 0;                   // m, a held sole point of a standing foot from where it was set down
  double sink = 0;                    // m, a sole point below the terrain
  double feet_gap = 1e9;              // m, feet_gap
  double straight_feet_gap = 1e9;     // m, the same in the straight walk
  double pelvis_off_path = 0;         // m
  double heading_step = 0;            // rad, a foot's heading change from one of its footholds to its next
  double bone_error = 0;              // m, FK thigh and shank against the body's
  double knee_backward = 0;           // m, the knee behind the hip-ankle line (against the foot's heading)
  double foothold_error = 0;          // m, a flat standing foot's ankle from its PlaneFoothold
  double foothold_heading_error = 0;  // rad
  double drop = 0;                    // m, path_pelvis_drop
  // m: how much further any leg point moves between two frames in the plane than in the straight walk (a
  // jump shows here; the outer foot's longer track and the swing foot's turn add a few mm)
  double extra_move = 0;
  double hip_turn =
      0;  // rad, a foot's heading against the pelvis's (the hip's rotation, with the gait's own)
  // m: how much more the laid walk's near-surface move (largest_drag_in_plane: a heel, ball or toe tip
  // within 1 mm of the ground in two successive frames, its move between them) is than the straight walk's
  double near_surface_extra = 0;
  bool finite = true;
  std::string summary() const {
    char text[400];
    std::snprintf(text, sizeof text,
                  "slide %.3g mm, sink %.3g mm, feet gap %.1f mm (straight %.1f), pelvis off path %.1f mm, "
                  "heading per stride %.1f deg, bones %.2g m, knee backward %.2g m, foothold %.2g m / %.2g "
                  "rad, drop %.2f mm, extra move %.2f mm, hip turn %.1f deg, near-surface extra %.3f mm",
                  slide * 1e3, sink * 1e3, feet_gap * 1e3, straight_feet_gap * 1e3, pelvis_off_path * 1e3,
                  heading_step / degrees, bone_error, knee_backward, foothold_error, foothold_heading_error,
                  drop * 1e3, extra_move * 1e3, hip_turn / degrees, near_surface_extra * 1e3);
    return text;
  }
};

// The height under a plane point: the PathTerrain's, or 0 for a level walk without one. Off the strip: NaN.
double ground_at(const PathTerrain* terrain, dvec2 p) {
  if (!terrain) return 0;
  const std::optional<double> h = terrain->height_at(p);
  return h ? *h : std::nan("");
}

PlaneWalkMeasures measure(const Motion& m, const GroundPath& path, const PathTerrain* terrain = nullptr) {
  PlaneWalkMeasures out;
  const Body& body = m.body;
  const std::vector<PlaneFoothold> holds = footholds_on_path(m, path);
  EXPECT_EQ(holds.size(), m.footsteps.size());
  for (std::size_t i = 0; i < holds.size(); ++i) {
    for (std::size_t j = i + 1; j < holds.size(); ++j) {
      if (holds[j].foot != holds[i].foot) continue;
      out.heading_step = std::max(out.heading_step, std::abs(wrapped(holds[j].heading - holds[i].heading)));
      break;
    }
  }
  // A standing foot's held points (walk_checks.hpp's rule, in 3D): flat all three, toe the toe tip, heel the
  // heel, ball the ball and toe tip; at a change of contact the points both hold.
  struct Anchor {
    Contact contact = Contact::none;
    dvec3 heel{0}, ball{0}, toe{0};
  };
  Anchor anchors[2];
  auto holds_heel = [](Contact x) { return x == Contact::flat || x == Contact::heel; };
  auto holds_ball = [](Contact x) { return x == Contact::flat || x == Contact::ball; };
  auto holds_toe = [](Contact x) { return x == Contact::flat || x == Contact::toe || x == Contact::ball; };
  std::vector<dvec3> last_laid, last_straight;
  std::vector<testing::PointsSample> laid_samples, straight_samples;
  for (std::size_t k = 0; k < m.frames.size(); ++k) {
    const Frame& f = m.frames[k];
    const SkeletonPose pose = pose_on_path(body, m, k, path);
    const SkeletonPoints p = skeleton_points(body, pose), straight = straight_points(m, k);
    laid_samples.push_back({f.time, p});
    straight_samples.push_back({f.time, straight});
    const std::vector<dvec3> laid_now = all_points(p), straight_now = all_points(straight);
    for (dvec3 q : laid_now) out.finite = out.finite && std::isfinite(q.x + q.y + q.z);
    for (std::size_t i = 0; k > 0 && i < laid_now.size(); ++i) {
      out.extra_move = std::max(out.extra_move, glm::length(laid_now[i] - last_laid[i]) -
                                                    glm::length(straight_now[i] - last_straight[i]));
    }
    last_laid = laid_now, last_straight = straight_now;
    out.feet_gap = std::min(out.feet_gap, feet_gap(p));
    out.straight_feet_gap = std::min(out.straight_feet_gap, feet_gap(straight));
    out.drop = std::max(out.drop, path_pelvis_drop(body, m, k, path));
    out.pelvis_off_path =
        std::max(out.pelvis_off_path, path.project({pose.pelvis.x, pose.pelvis.y}).distance);
    const dvec3 pelvis_forward = pose.pelvis_rotation * dvec3{1, 0, 0};
    const double pelvis_heading = std::atan2(pelvis_forward.y, pelvis_forward.x);
    for (Foot foot : {Foot::left, Foot::right}) {
      const LegPoints3& l = p.leg(foot);
      out.bone_error = std::max({out.bone_error, std::abs(glm::length(l.knee - l.hip) - body.geometry.thigh),
                                 std::abs(glm::length(l.ankle - l.knee) - body.geometry.shank)});
      // The knee ahead of the hip-ankle line, toward the foot's heading.
      const dvec3 line = glm::normalize(l.ankle - l.hip);
      const dvec3 off = (l.knee - l.hip) - glm::dot(l.knee - l.hip, line) * line;
      const double h = foot_heading(l);
      out.hip_turn = std::max(out.hip_turn, std::abs(wrapped(h - pelvis_heading)));
      out.knee_backward = std::max(out.knee_backward, -glm::dot(off, dvec3{std::cos(h), std::sin(h), 0}));
      // The sole's heel, ball and toe tip against the terrain under them (each PathTerrain query projects onto
      // every piece of the path: the test's cost).
      for (dvec3 q : {l.heel, l.ball, l.toe}) {
        const double below = ground_at(terrain, {q.x, q.y}) - q.z;
        if (!(below <= out.sink)) out.sink = std::isnan(below) ? 1e9 : below;
      }
      Anchor& a = anchors[foot == Foot::left ? 0 : 1];
      const Contact c = f.contact(foot);
      if (c == Contact::none) {
        a.contact = Contact::none;
      } else if (a.contact == Contact::none) {
        a = {c, l.heel, l.ball, l.toe};
      } else {
        auto moved = [](bool held, dvec3 now, dvec3 then) { return held ? glm::length(now - then) : 0.0; };
        out.slide = std::max({out.slide, moved(holds_heel(c) && holds_heel(a.contact), l.heel, a.heel),
                              moved(holds_ball(c) && holds_ball(a.contact), l.ball, a.ball),
                              moved(holds_toe(c) && holds_toe(a.contact), l.toe, a.toe)});
        if (c != a.contact) a = {c, l.heel, l.ball, l.toe};
      }
      if (c == Contact::flat) {
        // The foothold it stands on: its last one set down by now.
        const PlaneFoothold* hold = nullptr;
        for (const PlaneFoothold& candidate : holds)
          if (candidate.foot == foot && candidate.time <= f.time + 1e-9) hold = &candidate;
        if (hold) {
          out.foothold_error = std::max(out.foothold_error, glm::length(l.ankle - hold->ankle));
          out.foothold_heading_error =
              std::max(out.foothold_heading_error, std::abs(wrapped(foot_heading(l) - hold->heading)));
        }
      }
    }
  }
  const double laid_move =
      testing::largest_drag_in_plane(laid_samples, [&](dvec2 q) -> std::optional<double> {
        const double h = ground_at(terrain, q);
        return std::isnan(h) ? std::nullopt : std::optional<double>(h);
      });
  const double straight_move = testing::largest_drag(
      straight_samples, [&](double x) { return terrain ? terrain->profile().height_at(x) : 0.0; });
  out.near_surface_extra = laid_move - straight_move;
  return out;
}

void expect_sound(const PlaneWalkMeasures& w, const std::string& what, bool level = true) {
  SCOPED_TRACE(what + ": " + w.summary());
  EXPECT_TRUE(w.finite);
  EXPECT_LE(w.slide, 0.0005);
  EXPECT_LE(w.sink, 0.001);
  EXPECT_GE(w.feet_gap, 0.03);
  EXPECT_GE(w.feet_gap, w.straight_feet_gap - 0.015);  // the bend takes at most 1.5 cm off the straight gap
  if (level) {
    EXPECT_LE(w.pelvis_off_path, 0.10);
  }
  EXPECT_LE(w.heading_step, max_turn_per_step + 1e-9);
  EXPECT_LE(w.hip_turn, 0.5 * max_turn_per_step);  // plane_walk.hpp: the hip turns under half the limit
  EXPECT_LE(w.bone_error, 1e-9);
  EXPECT_LE(w.knee_backward, 1e-9);
  EXPECT_LE(w.foothold_error, 1e-6);
  EXPECT_LE(w.foothold_heading_error, 1e-6);
  EXPECT_LE(w.extra_move, 0.025);  // at 60 fps; the jump of a sharp corner is 0.29 m
  // Laying the walk onto the path adds at most 0.25 mm to a near-surface point's move in a frame (issue 14
  // item 7's 2 mm; plane_walk.cpp, swing_heading_share: before, the swing toe swept sideways at lift-off).
  EXPECT_LE(w.near_surface_extra, 0.00025);
}

// A corner path: `before` m along +x, a corner turning `turn` (left when positive) rounded by `radius`, then
// `after` m. Turns beyond 120 degrees are split into two corners of half the turn, just far enough apart.
GroundPath corner_path(double before, double turn, double radius, double after) {
  std::vector<dvec2> points{{0, 0}};
  const int corners = std::abs(turn) > 120 * degrees ? 2 : 1;
  const double each = turn / corners, cut = radius * std::tan(std::abs(each) / 2);
  dvec2 at{before + cut, 0};
  points.push_back(at);
  double heading = each;
  if (corners == 2) {
    at += (2 * cut + 0.02) * dvec2{std::cos(heading), std::sin(heading)};
    points.push_back(at);
    heading += each;
  }
  points.push_back(at + (cut + after) * dvec2{std::cos(heading), std::sin(heading)});
  return path_of(points, radius);
}

PathTerrain level_strip(const GroundPath& path) {
  auto laid =
      PathTerrain::lay(path, Terrain::from_features(std::vector{F::flat(path.length() + 1)}).value(), 0.5);
  EXPECT_TRUE(laid.ok()) << (laid.ok() ? "" : laid.error().message);
  return std::move(laid).value();
}

TEST(PlaneWalk, MinimumCornerRadiusFollowsTheTurningLimit) {
  EXPECT_NEAR(min_corner_radius(0.65) * max_turn_per_step, 2 * 0.65, 1e-12);
  EXPECT_GT(min_corner_radius(0.65), min_corner_radius(0.5));
  EXPECT_TRUE(std::isnan(min_corner_radius(-1)));
  EXPECT_TRUE(std::isnan(min_corner_radius(std::nan(""))));
  EXPECT_GE(max_turn_per_step, 30 * degrees);
  EXPECT_LE(max_turn_per_step, 45 * degrees);
}

TEST(PlaneWalk, PointsOnAStraightPathAreTheStraightFrameMoved) {
  const GroundPath path = path_of({{1, 2}, {1 + 3 * std::cos(0.7), 2 + 3 * std::sin(0.7)}}, 0);
  for (dvec3 p : {dvec3{0, 0, 0}, dvec3{1.5, 0.3, 0.2}, dvec3{-1, -0.2, 1}, dvec3{5, 0.1, 0}}) {
    const dvec3 q = point_on_path(path, p);
    EXPECT_NEAR(q.x, 1 + p.x * std::cos(0.7) - p.y * std::sin(0.7), 1e-12);
    EXPECT_NEAR(q.y, 2 + p.x * std::sin(0.7) + p.y * std::cos(0.7), 1e-12);
    EXPECT_EQ(q.z, p.z);
  }
}

TEST(PlaneWalk, AStraightPathAlongXIsTheStraightPose) {
  for (Gait gait : {Gait::human, Gait::paper}) {
    const Motion m = level_walk(8, gait);
    const GroundPath path = path_of({{0, 0}, {8, 0}}, 0);
    for (std::size_t k = 0; k < m.frames.size(); ++k) {
      const std::vector<dvec3> laid = all_points(laid_points(m, k, path)),
                               straight = all_points(straight_points(m, k));
      for (std::size_t i = 0; i < laid.size(); ++i) ASSERT_LE(glm::length(laid[i] - straight[i]), 1e-12) << k;
    }
  }
}

TEST(PlaneWalk, AStraightPathInAnyDirectionMovesTheWalkRigidly) {
  std::mt19937 random(14);
  std::uniform_real_distribution<double> angle(-pi, pi), unit(-5, 5);
  for (int trial = 0; trial < 12; ++trial) {
    const Gait gait = trial % 2 ? Gait::paper : Gait::human;
    const Motion m = level_walk(6, gait);
    const double h = angle(random);
    const dvec2 start{unit(random), unit(random)};
    const GroundPath path = path_of({start, start + 6.0 * dvec2{std::cos(h), std::sin(h)}}, 0.5);
    for (std::size_t k = 0; k < m.frames.size(); k += 3) {
      const std::vector<dvec3> laid = all_points(laid_points(m, k, path)),
                               straight = all_points(straight_points(m, k));
      for (std::size_t i = 0; i < laid.size(); ++i) {
        const dvec3 p = straight[i];
        const dvec3 moved{start.x + std::cos(h) * p.x - std::sin(h) * p.y,
                          start.y + std::sin(h) * p.x + std::cos(h) * p.y, p.z};
        ASSERT_LE(glm::length(laid[i] - moved), 1e-9) << "trial " << trial << " frame " << k;
      }
    }
  }
}

TEST(PlaneWalk, CornersOfNinetyAndOneEightyDegreesEitherWay) {
  const double r_min = min_corner_radius(0.65);
  for (Gait gait : {Gait::human, Gait::paper}) {
    for (double turn : {90 * degrees, -90 * degrees, 180 * degrees, -180 * degrees}) {
      for (double radius : {r_min, 1.5 * r_min, 3.0}) {
        const GroundPath path = corner_path(3, turn, radius, 3);
        const PathTerrain strip = level_strip(path);
        const Motion m = level_walk(path.length(), gait);
        char what[120];
        std::snprintf(what, sizeof what, "%s gait, turn %.0f deg, radius %.2f m", to_string(gait),
                      turn / degrees, radius);
        const PlaneWalkMeasures w = measure(m, path, &strip);
        expect_sound(w, what);
        std::printf("  %s: %s\n", what, w.summary().c_str());
      }
    }
  }
}

// In a turn the inside foot takes shorter steps than the outside one: a stride (one foot's foothold to its
// next) wholly on an arc of radius r is a chord of the foot's own circle, r - y inside and r + y outside (y
// the ankle's offset from the path), 2 (r -+ y) sin(stride / 2r).
TEST(PlaneWalk, TheInsideFootTakesShorterStepsInATurn) {
  const double radius = min_corner_radius(0.65);
  for (Gait gait : {Gait::human, Gait::paper}) {
    for (double turn : {90 * degrees, -90 * degrees}) {
      const GroundPath path = corner_path(3, turn, radius, 3);
      const double arc_start = 3, arc_end = 3 + radius * std::abs(turn);
      const Motion m = level_walk(path.length(), gait);
      const std::vector<PlaneFoothold> holds = footholds_on_path(m, path);
      int strides = 0;
      for (std::size_t i = 0; i < holds.size(); ++i) {
        for (std::size_t j = i + 1; j < holds.size(); ++j) {
          if (holds[j].foot != holds[i].foot) continue;
          const double s0 = m.footsteps[i].hold.x, s1 = m.footsteps[j].hold.x;
          if (s0 >= arc_start && s1 <= arc_end && s1 > s0) {
            const bool inside = (holds[i].foot == Foot::left) == (turn > 0);
            const PathProjection p = path.project({holds[i].ankle.x, holds[i].ankle.y});
            const double y = std::abs(p.offset), foot_radius = inside ? radius - y : radius + y;
            EXPECT_NEAR(glm::length(holds[j].ankle - holds[i].ankle),
                        2 * foot_radius * std::sin((s1 - s0) / (2 * radius)), 1e-9);
            ++strides;
          }
          break;
        }
      }
      EXPECT_GE(strides, 2) << to_string(gait) << " gait, turn " << turn / degrees;
    }
  }
}

// No jump: a leg point that jumps moves as far between two frames at any frame rate (0.29 m at a sharp
// corner); what the laid walk adds to the straight walk's motion between two frames must shrink with the
// frame time. At 60 fps it is up to 12 mm (the outer foot's longer track, the swing foot turning, and the
// square-root kink of a straight knee where the drop starts: plane_walk.cpp, pelvis_drop_for); at 960 fps
// at most half of that, and under 5 mm.
TEST(PlaneWalk, NothingJumpsBetweenFrames) {
  const double r_min = min_corner_radius(0.65);
  for (Gait gait : {Gait::human, Gait::paper}) {
    for (double turn : {90 * degrees, -90 * degrees, 180 * degrees, -180 * degrees}) {
      const GroundPath path = corner_path(3, turn, r_min, 3);
      const PlaneWalkMeasures slow = measure(level_walk(path.length(), gait, 0.65, 60), path),
                              fast = measure(level_walk(path.length(), gait, 0.65, 960), path);
      SCOPED_TRACE(std::string(to_string(gait)) + " gait, turn " + std::to_string(turn / degrees) +
                   ": 60 fps " + slow.summary() + "; 960 fps " + fast.summary());
      EXPECT_LE(fast.extra_move, 0.5 * slow.extra_move + 0.0005);
      EXPECT_LE(fast.extra_move, 0.005);
    }
  }
}

// Random paths: 1-3 corners of 30-180 degrees either way, all rounded by one radius from the minimum to twice
// it, straight pieces of 0.5-2.5 m between them (std::mt19937 with our own uniform mapping, as course.hpp, so
// the paths are the same on every platform).
class PathGenerator {
 public:
  explicit PathGenerator(std::uint32_t seed) : rng_(seed) {}
  GroundPath next(double min_radius) {
    const double radius = uniform(min_radius, 2 * min_radius);
    double heading = uniform(-pi, pi);
    std::vector<dvec2> points{{uniform(-5, 5), uniform(-5, 5)}};
    double pending_cut = 0;  // the last corner's cut, which the next leg starts with
    auto leg = [&](double straight, double next_turn) {
      const double cut = radius * std::tan(std::abs(next_turn) / 2);
      points.push_back(points.back() +
                       (pending_cut + straight + cut) * dvec2{std::cos(heading), std::sin(heading)});
      pending_cut = cut;
      heading += next_turn;
    };
    const int corners = 1 + static_cast<int>(rng_() % 3);
    double straight = uniform(1.5, 2.5);
    for (int i = 0; i < corners; ++i) {
      const double turn = (rng_() % 2 ? 1 : -1) * uniform(30, 180) * degrees;
      if (std::abs(turn) > 120 * degrees) {  // two corners of half the turn, just apart
        leg(straight, turn / 2);
        leg(0.02, turn / 2);
      } else {
        leg(straight, turn);
      }
      straight = uniform(0.5, 2.5);
    }
    leg(uniform(1.5, 2.5), 0);
    GroundPath path = path_of(points, radius);
    return comes_back_near_itself(path) ? next(min_radius) : path;
  }
  // A path that passes within 1.5 m of a part of itself 3 m or more before or after (a loop): its strip
  // would overlap itself, which a world cannot have.
  static bool comes_back_near_itself(const GroundPath& path) {
    std::vector<dvec2> samples;
    for (double s = 0; s <= path.length(); s += 0.1) samples.push_back(path.at(s).position);
    for (std::size_t i = 0; i < samples.size(); ++i)
      for (std::size_t j = i + 30; j < samples.size(); ++j)
        if (glm::length(samples[i] - samples[j]) < 1.5) return true;
    return false;
  }

 private:
  double uniform(double lo, double hi) {
    const double u = static_cast<double>(rng_() >> 5) / static_cast<double>(std::uint32_t{1} << 27);
    return lo + (hi - lo) * u;
  }
  std::mt19937 rng_;
};

TEST(PlaneWalk, TwoHundredRandomPathsInBothGaits) {
  PathGenerator paths(1414);
  PlaneWalkMeasures worst;
  worst.feet_gap = worst.straight_feet_gap = 1e9;
  for (int trial = 0; trial < 200; ++trial) {
    const GroundPath path = paths.next(min_corner_radius(0.65));
    for (Gait gait : {Gait::human, Gait::paper}) {
      const Motion m = level_walk(path.length(), gait);
      // Level ground at height 0 (a PathTerrain's query projects onto every piece of the path, which was half
      // the test's time; the corner and stairs tests use one).
      const PlaneWalkMeasures w = measure(m, path);
      expect_sound(w, "path " + std::to_string(trial) + ", " + to_string(gait) + " gait");
      worst.slide = std::max(worst.slide, w.slide), worst.sink = std::max(worst.sink, w.sink);
      worst.feet_gap = std::min(worst.feet_gap, w.feet_gap);
      worst.straight_feet_gap = std::min(worst.straight_feet_gap, w.straight_feet_gap);
      worst.pelvis_off_path = std::max(worst.pelvis_off_path, w.pelvis_off_path);
      worst.heading_step = std::max(worst.heading_step, w.heading_step);
      worst.bone_error = std::max(worst.bone_error, w.bone_error);
      worst.knee_backward = std::max(worst.knee_backward, w.knee_backward);
      worst.foothold_error = std::max(worst.foothold_error, w.foothold_error);
      worst.foothold_heading_error = std::max(worst.foothold_heading_error, w.foothold_heading_error);
      worst.drop = std::max(worst.drop, w.drop), worst.extra_move = std::max(worst.extra_move, w.extra_move);
      worst.hip_turn = std::max(worst.hip_turn, w.hip_turn);
      worst.near_surface_extra = std::max(worst.near_surface_extra, w.near_surface_extra);
      if (HasFailure()) return;
    }
  }
  std::printf("  worst of 200 paths, both gaits: %s\n", worst.summary().c_str());
}

// Stairs before and after a level landing where the path turns (90 degrees either way, or 180 as two
// corners), up and down, walked by the planner on the profile and laid with PathTerrain.
TEST(PlaneWalk, StairsBeforeAndAfterALandingThatTurns) {
  constexpr double half_width = 0.5, flight = 5 * 0.30;
  const double radius = 1.1 * min_corner_radius(0.65);
  for (double rise : {0.15, -0.15}) {
    for (double turn : {90 * degrees, -90 * degrees, 180 * degrees}) {
      // The landing holds the corner's arcs with half the width and 0.2 m to spare on either side.
      const double arc_start = 2 + flight + half_width + 0.2, after = half_width + 0.2 + flight + 1.6;
      const GroundPath path = corner_path(arc_start, turn, radius, after);
      const double landing = path.length() - 2 - 2 * flight - 1.6;
      const Terrain profile =
          Terrain::from_features(std::vector{F::flat(2), F::stairs(5, rise, 0.30), F::flat(landing),
                                             F::stairs(5, rise, 0.30), F::flat(1.6)})
              .value();
      auto laid = PathTerrain::lay(path, profile, half_width);
      ASSERT_TRUE(laid.ok()) << laid.error().message;
      for (Gait gait : {Gait::human, Gait::paper}) {
        WalkOptions options;
        options.gait = gait;
        auto m = walk_route(profile, Body{}, PlannerSettings{}, Route{0.3, path.length() - 0.5}, {}, options);
        ASSERT_TRUE(m.ok()) << m.error().message;
        char what[120];
        std::snprintf(what, sizeof what, "%s gait, stairs %+.2f, turn %.0f deg on the landing",
                      to_string(gait), rise, turn / degrees);
        const PlaneWalkMeasures w = measure(*m, path, &*laid);
        expect_sound(w, what, false);
        std::printf("  %s: %s\n", what, w.summary().c_str());
      }
    }
  }
}

// Corners sharper than the turning limit allows (half the minimum radius, and a sharp corner, radius 0): the
// world reader refuses them; laid anyway, nothing is NaN, bones and standing feet hold, but the feet turn
// beyond the limit, and at a sharp corner the pelvis and the swing foot jump where their arc length passes it.
TEST(PlaneWalk, CornersSharperThanTheLimitStayFiniteAndSayWhatBreaks) {
  for (double radius : {0.5 * min_corner_radius(0.65), 0.3, 0.0}) {
    for (Gait gait : {Gait::human, Gait::paper}) {
      const GroundPath path = corner_path(3, 90 * degrees, radius, 3);
      const Motion m = level_walk(path.length(), gait);
      const PlaneWalkMeasures w = measure(m, path);
      char what[120];
      std::snprintf(what, sizeof what, "%s gait, 90 deg corner of radius %.2f m", to_string(gait), radius);
      SCOPED_TRACE(std::string(what) + ": " + w.summary());
      EXPECT_TRUE(w.finite);
      EXPECT_LE(w.slide, 0.0005);
      EXPECT_LE(w.bone_error, 1e-9);
      EXPECT_GT(w.heading_step, max_turn_per_step);
      std::printf("  %s: %s\n", what, w.summary().c_str());
    }
  }
}

}  // namespace
}  // namespace stride
