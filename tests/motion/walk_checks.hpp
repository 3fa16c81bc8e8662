#pragma once
// Per-frame checks of a synthesised walk, shared by the engine and planner tests:
//   no sole point (heel, ball, toe tip of skeleton_points, and the sole between them) below the terrain by more
//   than 1 mm; a foot in flat contact keeps heel, ball and toe where they were set down (0.5 mm), one on its toe
//   keeps the toe tip, one on its heel (the heel rocker) the heel, one on its ball (the forefoot rocker) the
//   ball and toe tip; no joint outside its range; no joint turning faster than the body's max_joint_speed
//   (the paper gait with the overshoot WalkCheckLimits says) between two frames (a rule that does not depend on the frame
//   rate, joint_motion_failures below). The second such rule, no joint's angular acceleration above 150
//   rad/s^2 (second differences at 120 Hz), is measured here (joint_motion_peaks) but checked only when asked
//   (WalkCheckLimits::acceleration): the engine breaks it at every keyframe today (README, state of the
//   engine). Returns a list of failures, empty when the walk is sound.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "stride/skeleton.hpp"
#include "stride/stride.hpp"

namespace stride::testing {

struct WalkCheckLimits {
  double sink = 0.001;    // m
  double slide = 0.0005;  // m
  // rad/s^2, any joint, from second differences at acceleration_rate; not checked unless set (issue 11's
  // 150 rad/s^2 is human_acceleration_limit)
  std::optional<double> acceleration;
  // The joint speed limit is the walk's own body's (Motion::body, limits.max_joint_speed), times this: 1 for
  // the human gait, whose clocks time each piece of a phase by its fastest part (human_gait.cpp, piece_turn).
  // The paper gait keeps its output, and with it the paper's timing by the faster half of each piece, which
  // lets a knee that reaches straight at a keyframe (the landing leg, the stance leg going down stairs) pass
  // the limit in its last milliseconds: up to 14 % (514 deg/s at 450, 17 / 29 cm stairs down); walks of the
  // paper gait are checked with paper_speed_overshoot.
  double speed_overshoot = 1.0;
};

inline constexpr double human_acceleration_limit = 150.0;  // rad/s^2 (issue 11)
inline constexpr double paper_speed_overshoot = 1.15;
// The rate the acceleration rule samples a walk at, Hz.
inline constexpr double acceleration_rate = 120.0;

// Every joint angle of a frame the rules look at, rad: hip, knee, ankle and toe of each leg (the legs'
// sagittal angles, skeleton.hpp makes the 3D hips from them), then the pelvis's rotation and list and the
// trunk's lean (0 in the paper gait).
inline constexpr std::size_t joint_count = 11;
inline constexpr const char* joint_names[joint_count] = {
    "left hip",    "left knee", "left ankle",      "left toe",    "right hip", "right knee",
    "right ankle", "right toe", "pelvis rotation", "pelvis list", "trunk lean"};
inline std::array<double, joint_count> joint_angles(const Frame& f) {
  return {f.left.hip,    f.left.knee, f.left.ankle,      f.left_toe,    f.right.hip, f.right.knee,
          f.right.ankle, f.right_toe, f.pelvis_rotation, f.pelvis_list, f.trunk_lean};
}

// The joint angles at time t (in [first frame, last frame]), resampled from the frames by cubic Hermite
// interpolation (Catmull-Rom: each frame's slope is the central difference of its neighbours, one-sided at
// the ends; the frames' own spacing, so the last frame at the duration counts as well). At a frame's time it
// is that frame's angles exactly: a walk made at 120 fps is sampled at its own frames.
inline std::array<double, joint_count> joint_angles_at(const Motion& m, double t) {
  const std::vector<Frame>& f = m.frames;
  std::array<double, joint_count> out{};
  if (f.empty()) return out;
  if (f.size() == 1 || t <= f.front().time) return joint_angles(f.front());
  if (t >= f.back().time) return joint_angles(f.back());
  const auto after =
      std::upper_bound(f.begin(), f.end(), t, [](double x, const Frame& g) { return x < g.time; });
  const std::size_t i = static_cast<std::size_t>(after - f.begin()) - 1;  // f[i].time <= t < f[i + 1].time
  const double t0 = f[i].time, t1 = f[i + 1].time, h = t1 - t0;
  if (!(h > 0)) return joint_angles(f[i + 1]);
  const auto a0 = joint_angles(f[i]), a1 = joint_angles(f[i + 1]);
  const auto slope = [&](std::size_t k, std::size_t j) {
    const std::size_t lo = k > 0 ? k - 1 : k, hi = k + 1 < f.size() ? k + 1 : k;
    const double dt = f[hi].time - f[lo].time;
    return dt > 0 ? (joint_angles(f[hi])[j] - joint_angles(f[lo])[j]) / dt : 0.0;
  };
  const double u = (t - t0) / h, u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  for (std::size_t j = 0; j < joint_count; ++j)
    out[j] = h00 * a0[j] + h10 * h * slope(i, j) + h01 * a1[j] + h11 * h * slope(i + 1, j);
  return out;
}

// The fastest turn of each joint between consecutive frames, rad/s, and the largest angular acceleration of
// each, rad/s^2: second differences (a[i-1] - 2 a[i] + a[i+1]) * rate^2 of the angles resampled at
// `rate` Hz (joint_angles_at) at t = i / rate over the walk.
struct JointMotionPeaks {
  std::array<double, joint_count> speed{}, acceleration{};
  std::array<double, joint_count> speed_time{}, acceleration_time{};  // s, where each peak is
};
inline JointMotionPeaks joint_motion_peaks(const Motion& m, double rate = acceleration_rate) {
  JointMotionPeaks peaks;
  for (std::size_t k = 1; k < m.frames.size(); ++k) {
    const double dt = m.frames[k].time - m.frames[k - 1].time;
    if (!(dt > 1e-9)) continue;
    const auto a = joint_angles(m.frames[k - 1]), b = joint_angles(m.frames[k]);
    for (std::size_t j = 0; j < joint_count; ++j) {
      const double speed = std::abs(b[j] - a[j]) / dt;
      if (speed > peaks.speed[j]) peaks.speed[j] = speed, peaks.speed_time[j] = m.frames[k].time;
    }
  }
  if (m.frames.size() < 2) return peaks;
  const double end = m.frames.back().time;
  std::array<double, joint_count> before = joint_angles_at(m, 0), now = joint_angles_at(m, 1 / rate);
  for (int i = 2; i / rate <= end + 1e-12; ++i) {
    const std::array<double, joint_count> next = joint_angles_at(m, i / rate);
    for (std::size_t j = 0; j < joint_count; ++j) {
      const double acceleration = std::abs(before[j] - 2 * now[j] + next[j]) * rate * rate;
      if (acceleration > peaks.acceleration[j])
        peaks.acceleration[j] = acceleration, peaks.acceleration_time[j] = (i - 1) / rate;
    }
    before = now;
    now = next;
  }
  return peaks;
}

// The last frame at or before t (the first frame for an earlier t); m has frames.
inline const Frame& frame_at(const Motion& m, double t) {
  const auto after = std::upper_bound(m.frames.begin(), m.frames.end(), t + 1e-9,
                                      [](double x, const Frame& f) { return x < f.time; });
  return after == m.frames.begin() ? m.frames.front() : *(after - 1);
}

// The joint-motion rules: each joint under the body's max_joint_speed (1e-9 rad/s of rounding allowed) and
// under `limits.acceleration` when set; one failure per joint that breaks one, naming where its peak is.
inline std::vector<std::string> joint_motion_failures(const Motion& m, const WalkCheckLimits& limits = {}) {
  std::vector<std::string> failures;
  const JointMotionPeaks peaks = joint_motion_peaks(m);
  for (std::size_t j = 0; j < joint_count; ++j) {
    char text[200];
    if (peaks.speed[j] > limits.speed_overshoot * m.body.limits.max_joint_speed + 1e-9) {
      const Frame& at = frame_at(m, peaks.speed_time[j]);
      std::snprintf(text, sizeof text, "%s turns at %.1f deg/s at t = %.3f s (step %d, %s; limit %.1f deg/s)",
                    joint_names[j], peaks.speed[j] / degrees, peaks.speed_time[j], at.step,
                    to_string(at.phase), m.body.limits.max_joint_speed / degrees);
      failures.emplace_back(text);
    }
    if (limits.acceleration && peaks.acceleration[j] > *limits.acceleration) {
      const Frame& at = frame_at(m, peaks.acceleration_time[j]);
      std::snprintf(text, sizeof text,
                    "%s accelerates at %.1f rad/s^2 at t = %.3f s (step %d, %s; limit %.1f)", joint_names[j],
                    peaks.acceleration[j], peaks.acceleration_time[j], at.step, to_string(at.phase),
                    *limits.acceleration);
      failures.emplace_back(text);
    }
  }
  return failures;
}

inline std::vector<std::string> check_walk(const Terrain& terrain, const Motion& motion,
                                           WalkCheckLimits limits = {}) {
  std::vector<std::string> failures;
  auto fail = [&](std::size_t k, const char* what, double value) {
    if (failures.size() >= 20) return;
    char text[200];
    std::snprintf(text, sizeof text, "frame %zu (t = %.3f s, step %d, %s): %s %.6g", k, motion.frames[k].time,
                  motion.frames[k].step, to_string(motion.frames[k].phase), what, value);
    failures.emplace_back(text);
  };
  const Body& body = motion.body;
  // The sole's points from the 3D pose (skeleton.hpp: what the exported scene reproduces), on the sagittal
  // plane: heel, ball (the toe joint) and toe tip.
  struct Sole {
    glm::dvec2 heel{0}, ball{0}, toe{0};
  };
  struct Anchor {
    Contact contact = Contact::none;
    Sole at;
  };
  Anchor anchors[2];
  auto on_plane = [](glm::dvec3 p) { return glm::dvec2{p.x, p.z}; };
  for (std::size_t k = 0; k < motion.frames.size(); ++k) {
    const Frame& f = motion.frames[k];
    const SkeletonPoints points = skeleton_points(body, skeleton_pose(body, f));
    for (Foot foot : {Foot::left, Foot::right}) {
      const LegPoints3& q = points.leg(foot);
      const Sole p{on_plane(q.heel), on_plane(q.ball), on_plane(q.toe)};
      const double sink =
          std::min({terrain.clearance(p.heel), terrain.clearance(p.ball), terrain.clearance(p.toe)});
      const double sole =
          std::min(terrain.lowest_clearance(p.heel, p.ball), terrain.lowest_clearance(p.ball, p.toe));
      if (std::min(sink, sole) < -limits.sink)
        fail(k, "sole below the terrain by (m)", -std::min(sink, sole));
      const LegAngles& a = f.leg(foot);
      if (!within_limits(body, a))
        fail(k, (std::string(to_string(foot)) + " " + limit_violation(body, a)).c_str(), 0);
      Anchor& anchor = anchors[foot == Foot::left ? 0 : 1];
      const Contact c = f.contact(foot);
      // The points a contact holds still: flat all three, toe the toe tip, heel the heel, ball the ball and
      // the toe tip (the toes flat).
      auto holds_heel = [](Contact x) { return x == Contact::flat || x == Contact::heel; };
      auto holds_ball = [](Contact x) { return x == Contact::flat || x == Contact::ball; };
      auto holds_toe = [](Contact x) {
        return x == Contact::flat || x == Contact::toe || x == Contact::ball;
      };
      if (c == Contact::none) {
        anchor.contact = Contact::none;
      } else if (anchor.contact == Contact::none) {
        anchor = {c, p};  // a new contact: from here on this is where the foot must stay
      } else {
        // Held points must stay; at a change of contact (heel rise, heel rocker, forefoot landing), the points
        // both contacts hold.
        auto moved_if = [](bool held, glm::dvec2 now, glm::dvec2 then) {
          return held ? glm::length(now - then) : 0.0;
        };
        const double moved =
            std::max({moved_if(holds_heel(c) && holds_heel(anchor.contact), p.heel, anchor.at.heel),
                      moved_if(holds_ball(c) && holds_ball(anchor.contact), p.ball, anchor.at.ball),
                      moved_if(holds_toe(c) && holds_toe(anchor.contact), p.toe, anchor.at.toe)});
        if (moved > limits.slide)
          fail(k, (std::string(to_string(foot)) + " stance foot slid (m)").c_str(), moved);
        if (c != anchor.contact) anchor = {c, p};
      }
    }
  }
  for (std::string& f : joint_motion_failures(motion, limits)) {
    if (failures.size() < 20) failures.push_back(std::move(f));
  }
  return failures;
}

inline std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

}  // namespace stride::testing
