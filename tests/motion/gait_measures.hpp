#pragma once
// Measurements of a walk from its 3D points alone (SkeletonPoints per sample, as forward kinematics gives them
// or as decoded from an exported file): pure functions, so the engine tests and the X3D round-trip tests
// measure the same way. Engine frame 3D: x forward, y to the walker's left, z up; m, s, rad.
//
// How each is measured:
//   pelvis_rotation_range / pelvis_list_range: the hip-to-hip line (right hip to left hip); rotation is its
//     turn about the vertical, atan2(-dx, dy); list its tilt, atan2(dz, |(dx, dy)|) (positive: the right hip
//     lower); each as (max - min) / 2 over the samples, so +-4 deg gives 4 deg.
//   pelvis_sideways_excursion: max - min of the hip midpoint's y.
//   pelvis_vertical_excursion: max - min of the hip midpoint's z over the samples (the caller passes the
//     steady part of a level walk).
//   knee_flexion: the angle between the thigh (hip to knee) and the shank (knee to ankle) vectors.
//   measured_speed: the hip midpoint's x travel over the time between the first and the last sample.
//   drag: for each foot, the largest horizontal move of a sole point (heel, ball, toe) between consecutive
//     samples while that point is within `near` of the ground height under it.
#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <vector>

#include "stride/skeleton.hpp"

namespace stride::testing {

struct PointsSample {
  double time = 0;  // s
  SkeletonPoints points;
};

inline glm::dvec3 hip_midpoint(const SkeletonPoints& p) { return 0.5 * (p.left.hip + p.right.hip); }

inline double pelvis_rotation(const SkeletonPoints& p) {
  const glm::dvec3 d = p.left.hip - p.right.hip;
  return std::atan2(-d.x, d.y);
}
inline double pelvis_list(const SkeletonPoints& p) {
  const glm::dvec3 d = p.left.hip - p.right.hip;
  return std::atan2(d.z, std::hypot(d.x, d.y));
}

// (max - min) / 2 of a measure over the samples.
inline double half_range(const std::vector<PointsSample>& samples,
                         const std::function<double(const SkeletonPoints&)>& measure) {
  if (samples.empty()) return 0;
  double lo = measure(samples.front().points), hi = lo;
  for (const PointsSample& s : samples) {
    lo = std::min(lo, measure(s.points));
    hi = std::max(hi, measure(s.points));
  }
  return 0.5 * (hi - lo);
}
inline double pelvis_rotation_range(const std::vector<PointsSample>& s) {
  return half_range(s, pelvis_rotation);
}
inline double pelvis_list_range(const std::vector<PointsSample>& s) { return half_range(s, pelvis_list); }
inline double pelvis_sideways_excursion(const std::vector<PointsSample>& s) {
  return 2 * half_range(s, [](const SkeletonPoints& p) { return hip_midpoint(p).y; });
}
inline double pelvis_vertical_excursion(const std::vector<PointsSample>& s) {
  return 2 * half_range(s, [](const SkeletonPoints& p) { return hip_midpoint(p).z; });
}

inline double knee_flexion(const LegPoints3& leg) {
  const glm::dvec3 thigh = glm::normalize(leg.knee - leg.hip), shank = glm::normalize(leg.ankle - leg.knee);
  return std::acos(std::clamp(glm::dot(thigh, shank), -1.0, 1.0));
}

inline double measured_speed(const std::vector<PointsSample>& s) {
  if (s.size() < 2 || s.back().time <= s.front().time) return 0;
  return (hip_midpoint(s.back().points).x - hip_midpoint(s.front().points).x) /
         (s.back().time - s.front().time);
}

// The largest horizontal move between consecutive samples of a sole point within `near` of the ground
// (ground_height(x) gives the surface under a point), m.
inline double largest_drag(const std::vector<PointsSample>& s,
                           const std::function<double(double x)>& ground_height, double near = 0.001) {
  double worst = 0;
  for (std::size_t k = 1; k < s.size(); ++k) {
    for (Foot foot : {Foot::left, Foot::right}) {
      const LegPoints3 &a = s[k - 1].points.leg(foot), &b = s[k].points.leg(foot);
      for (auto point : {&LegPoints3::heel, &LegPoints3::ball, &LegPoints3::toe}) {
        const glm::dvec3 p = a.*point, q = b.*point;
        const bool near_ground = p.z - ground_height(p.x) < near && q.z - ground_height(q.x) < near;
        if (near_ground) worst = std::max(worst, std::hypot(q.x - p.x, q.y - p.y));
      }
    }
  }
  return worst;
}

}  // namespace stride::testing
