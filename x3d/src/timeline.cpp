#include "stride/x3d/timeline.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>

namespace stride::x3d {

namespace {

constexpr std::array<JointId, 10> moving_joints = {
    JointId::l_hip,   JointId::l_knee,     JointId::l_ankle, JointId::r_hip,      JointId::r_knee,
    JointId::r_ankle, JointId::l_shoulder, JointId::l_elbow, JointId::r_shoulder, JointId::r_elbow};

// Index of the last key <= fraction (0 when before the first).
std::size_t segment_of(const std::vector<double>& key, double fraction) {
  auto it = std::upper_bound(key.begin(), key.end(), fraction);
  if (it == key.begin()) return 0;
  return static_cast<std::size_t>(it - key.begin()) - 1;
}

template <class T>
T interpolate(const std::vector<double>& key, const std::vector<T>& value, double fraction) {
  if (fraction <= key.front()) return value.front();
  if (fraction >= key.back()) return value.back();
  const std::size_t i = segment_of(key, fraction);
  const double span = key[i + 1] - key[i];
  const double u = span > 0 ? (fraction - key[i]) / span : 1.0;
  return value[i] + (value[i + 1] - value[i]) * u;
}

// Douglas-Peucker over sample indices [first, last]: marks in `keep` the samples needed so that interpolating
// between kept samples reproduces every sample within `bound`. error(a, b, i) is the error at i between a and
// b.
void simplify(std::size_t first, std::size_t last, double bound,
              const std::function<double(std::size_t, std::size_t, std::size_t)>& error,
              std::vector<char>& keep) {
  std::vector<std::pair<std::size_t, std::size_t>> stack{{first, last}};
  while (!stack.empty()) {
    auto [a, b] = stack.back();
    stack.pop_back();
    keep[a] = keep[b] = 1;
    if (b <= a + 1) continue;
    double worst = -1;
    std::size_t worst_i = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double e = error(a, b, i);
      if (e > worst) {
        worst = e;
        worst_i = i;
      }
    }
    if (worst > bound) {
      stack.push_back({a, worst_i});
      stack.push_back({worst_i, b});
    }
  }
}

template <class T>
std::pair<std::vector<double>, std::vector<T>> kept(const std::vector<double>& key,
                                                    const std::vector<T>& value,
                                                    const std::vector<char>& keep) {
  std::pair<std::vector<double>, std::vector<T>> out;
  for (std::size_t i = 0; i < key.size(); ++i) {
    if (keep[i]) {
      out.first.push_back(key[i]);
      out.second.push_back(value[i]);
    }
  }
  return out;
}

}  // namespace

HumanoidPose scene_pose(const HumanoidModel& humanoid, const Body& body, const Frame& frame) {
  (void)body;
  HumanoidPose pose;
  pose.root_translation = {0, frame.pelvis.y - humanoid.hip_height, frame.pelvis.x};
  auto& a = pose.angle;
  a[index(JointId::l_hip)] = -frame.left.hip;
  a[index(JointId::l_knee)] = frame.left.knee;
  a[index(JointId::l_ankle)] = -frame.left.ankle;
  a[index(JointId::r_hip)] = -frame.right.hip;
  a[index(JointId::r_knee)] = frame.right.knee;
  a[index(JointId::r_ankle)] = -frame.right.ankle;
  const double left_arm = 0.5 * (frame.right.hip - frame.left.hip);
  const double right_arm = -left_arm;
  a[index(JointId::l_shoulder)] = -left_arm;
  a[index(JointId::r_shoulder)] = -right_arm;
  a[index(JointId::l_elbow)] = -(12 * degrees + 0.4 * std::max(0.0, left_arm));
  a[index(JointId::r_elbow)] = -(12 * degrees + 0.4 * std::max(0.0, right_arm));
  return pose;
}

Timelines sample_timelines(const HumanoidModel& humanoid, const Body& body, const Motion& motion) {
  Timelines t;
  t.duration = motion.duration;
  t.rotations.resize(moving_joints.size());
  for (std::size_t j = 0; j < moving_joints.size(); ++j) t.rotations[j].joint = moving_joints[j];
  double last_time = -1;
  for (const Frame& frame : motion.frames) {
    if (t.frames > 0 && frame.time <= last_time) continue;
    last_time = frame.time;
    ++t.frames;
    const double fraction = std::clamp(motion.duration > 0 ? frame.time / motion.duration : 0.0, 0.0, 1.0);
    const HumanoidPose pose = scene_pose(humanoid, body, frame);
    t.root.key.push_back(fraction);
    t.root.value.push_back(pose.root_translation);
    for (AngleTrack& track : t.rotations) {
      track.key.push_back(fraction);
      track.angle.push_back(pose.angle[index(track.joint)]);
    }
  }
  if (!t.root.key.empty() && t.root.key.front() > 0.0) {
    t.root.key.insert(t.root.key.begin(), 0.0);
    t.root.value.insert(t.root.value.begin(), t.root.value.front());
    for (AngleTrack& track : t.rotations) {
      track.key.insert(track.key.begin(), 0.0);
      track.angle.insert(track.angle.begin(), track.angle.front());
    }
  }
  // The engine's last frame may fall short of the duration; the last pose then holds to the end of the cycle.
  if (!t.root.key.empty() && t.root.key.back() < 1.0) {
    t.root.key.push_back(1.0);
    t.root.value.push_back(t.root.value.back());
    for (AngleTrack& track : t.rotations) {
      track.key.push_back(1.0);
      track.angle.push_back(track.angle.back());
    }
  }
  if (t.root.key.size() == 1) {  // a single frame: a still pose over the whole cycle
    t.root.key = {0.0, 1.0};
    t.root.value.push_back(t.root.value.back());
    for (AngleTrack& track : t.rotations) {
      track.key = {0.0, 1.0};
      track.angle.push_back(track.angle.back());
    }
  }
  return t;
}

glm::dvec3 evaluate(const PositionTrack& track, double fraction) {
  return interpolate(track.key, track.value, fraction);
}

double evaluate(const AngleTrack& track, double fraction) {
  return interpolate(track.key, track.angle, fraction);
}

HumanoidPose evaluate_pose(const Timelines& timelines, double fraction) {
  HumanoidPose pose;
  pose.root_translation = evaluate(timelines.root, fraction);
  for (const AngleTrack& track : timelines.rotations)
    pose.angle[index(track.joint)] = evaluate(track, fraction);
  return pose;
}

namespace {

// Which keys each track keeps: the root's, then one list per rotation track, each indexed by frame.
struct KeptKeys {
  std::vector<char> root;
  std::vector<std::vector<char>> rotations;
};

// Douglas-Peucker on each track's own interpolation error: the root within `root_bound` (m), each joint angle
// within `joint_bound` (rad).
KeptKeys simplify_tracks(const Timelines& full, double root_bound, double joint_bound) {
  const std::size_t n = full.root.key.size();
  const std::vector<double>& key = full.root.key;
  KeptKeys keep{std::vector<char>(n, 0),
                std::vector<std::vector<char>>(full.rotations.size(), std::vector<char>(n, 0))};
  simplify(
      0, n - 1, root_bound,
      [&](std::size_t a, std::size_t b, std::size_t i) {
        const double u = (key[i] - key[a]) / (key[b] - key[a]);
        const glm::dvec3 p = full.root.value[a] + (full.root.value[b] - full.root.value[a]) * u;
        return glm::length(p - full.root.value[i]);
      },
      keep.root);
  for (std::size_t r = 0; r < full.rotations.size(); ++r) {
    const std::vector<double>& angle = full.rotations[r].angle;
    simplify(
        0, n - 1, joint_bound,
        [&](std::size_t a, std::size_t b, std::size_t i) {
          const double u = (key[i] - key[a]) / (key[b] - key[a]);
          return std::abs(angle[a] + (angle[b] - angle[a]) * u - angle[i]);
        },
        keep.rotations[r]);
  }
  return keep;
}

// The rotation tracks that move the foot on `side` (its hip, knee and ankle).
std::vector<std::size_t> leg_tracks(const Timelines& full, const HumanoidModel& humanoid, Side side) {
  std::vector<std::size_t> tracks;
  for (std::size_t r = 0; r < full.rotations.size(); ++r) {
    const JointModel& j = humanoid.joint(full.rotations[r].joint);
    const JointId id = j.id;
    const bool leg = id == JointId::l_hip || id == JointId::l_knee || id == JointId::l_ankle ||
                     id == JointId::r_hip || id == JointId::r_knee || id == JointId::r_ankle;
    if (leg && j.side == side) tracks.push_back(r);
  }
  return tracks;
}

// Where the full timelines put the foot on `side` at every key.
std::vector<FootPoints> foot_targets(const Timelines& full, const HumanoidModel& humanoid, Side side) {
  std::vector<FootPoints> target;
  target.reserve(full.root.key.size());
  for (std::size_t i = 0; i < full.root.key.size(); ++i) {
    HumanoidPose pose;
    pose.root_translation = full.root.value[i];
    for (const AngleTrack& track : full.rotations) pose.angle[index(track.joint)] = track.angle[i];
    target.push_back(foot_points(humanoid, pose, side));
  }
  return target;
}

Timelines with_kept_keys(const Timelines& full, const KeptKeys& keep) {
  Timelines out;
  out.duration = full.duration;
  out.frames = full.frames;
  std::tie(out.root.key, out.root.value) = kept(full.root.key, full.root.value, keep.root);
  for (std::size_t r = 0; r < full.rotations.size(); ++r) {
    AngleTrack track;
    track.joint = full.rotations[r].joint;
    std::tie(track.key, track.angle) =
        kept(full.rotations[r].key, full.rotations[r].angle, keep.rotations[r]);
    out.rotations.push_back(std::move(track));
  }
  return out;
}

// One pass over the foot on one side: for each stretch of keys where the reduced foot is further than
// `foot_bound` from its target, the key at the stretch's worst frame is put back in the root and the leg's
// tracks. True when a key was put back.
bool restore_foot_keys(const Timelines& reduced, const std::vector<double>& key,
                       const HumanoidModel& humanoid, Side side, const std::vector<FootPoints>& target,
                       const std::vector<std::size_t>& leg, double foot_bound, KeptKeys& keep) {
  const std::size_t n = key.size();
  bool changed = false;
  std::size_t run_worst = n;
  double run_error = 0;
  auto close_run = [&]() {
    if (run_worst == n) return;
    keep.root[run_worst] = 1;
    for (std::size_t r : leg) keep.rotations[r][run_worst] = 1;
    changed = true;
    run_worst = n;
    run_error = 0;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const FootPoints got = foot_points(humanoid, evaluate_pose(reduced, key[i]), side);
    const FootPoints& want = target[i];
    const double error = std::max({glm::length(got.ankle - want.ankle), glm::length(got.heel - want.heel),
                                   glm::length(got.toe - want.toe)});
    if (error > foot_bound) {
      if (error > run_error) {
        run_error = error;
        run_worst = i;
      }
    } else {
      close_run();
    }
  }
  close_run();
  return changed;
}

}  // namespace

Timelines reduce_keys(const Timelines& full, const HumanoidModel& humanoid, const ReductionBounds& bounds) {
  if (full.root.key.size() <= 2) return full;
  constexpr double margin = 0.95;  // room for the writers' text rounding
  KeptKeys keep = simplify_tracks(full, margin * bounds.foot_m / 2, margin * bounds.joint_rad);
  const std::array<Side, 2> sides = {Side::left, Side::right};
  std::array<std::vector<FootPoints>, 2> target;
  std::array<std::vector<std::size_t>, 2> leg;
  for (std::size_t s = 0; s < 2; ++s) {
    target[s] = foot_targets(full, humanoid, sides[s]);
    leg[s] = leg_tracks(full, humanoid, sides[s]);
  }
  for (int pass = 0; pass < 10000; ++pass) {
    Timelines reduced = with_kept_keys(full, keep);
    bool changed = false;
    for (std::size_t s = 0; s < 2; ++s) {
      changed |= restore_foot_keys(reduced, full.root.key, humanoid, sides[s], target[s], leg[s],
                                   margin * bounds.foot_m, keep);
    }
    if (!changed) return reduced;
  }
  return full;
}

}  // namespace stride::x3d
