#include "stride/x3d/timeline.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>

#include "stride/skeleton.hpp"

namespace stride::x3d {

namespace {

constexpr std::array<JointId, 14> moving_joints = {
    JointId::sacroiliac, JointId::vl5,     JointId::l_hip,      JointId::l_knee,  JointId::l_ankle,
    JointId::l_toe,      JointId::r_hip,   JointId::r_knee,     JointId::r_ankle, JointId::r_toe,
    JointId::l_shoulder, JointId::l_elbow, JointId::r_shoulder, JointId::r_elbow};

// Index of the last key <= fraction (0 when before the first).
std::size_t segment_of(const std::vector<double>& key, double fraction) {
  auto it = std::upper_bound(key.begin(), key.end(), fraction);
  if (it == key.begin()) return 0;
  return static_cast<std::size_t>(it - key.begin()) - 1;
}

// Shortest-arc spherical linear interpolation (X3D's OrientationInterpolator), normalised.
glm::dquat slerp(const glm::dquat& a, glm::dquat b, double u) {
  double d = glm::dot(a, b);
  if (d < 0) {
    b = -b;
    d = -d;
  }
  glm::dquat r;
  if (d > 0.9999999) {  // nearly the same rotation: linear, then normalised
    r = a + (b - a) * u;
  } else {
    const double theta = std::acos(d), s = std::sin(theta);
    r = a * (std::sin((1 - u) * theta) / s) + b * (std::sin(u * theta) / s);
  }
  return glm::normalize(r);
}

glm::dvec3 mix(const glm::dvec3& a, const glm::dvec3& b, double u) { return a + (b - a) * u; }
glm::dquat mix(const glm::dquat& a, const glm::dquat& b, double u) { return slerp(a, b, u); }

template <class T>
T interpolate(const std::vector<double>& key, const std::vector<T>& value, double fraction) {
  if (fraction <= key.front()) return value.front();
  if (fraction >= key.back()) return value.back();
  const std::size_t i = segment_of(key, fraction);
  const double span = key[i + 1] - key[i];
  const double u = span > 0 ? (fraction - key[i]) / span : 1.0;
  return mix(value[i], value[i + 1], u);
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

glm::dvec3 to_scene(glm::dvec3 e) { return {e.y, e.z, e.x}; }
glm::dquat to_scene(const glm::dquat& q) { return glm::dquat{q.w, q.y, q.z, q.x}; }

HumanoidPose scene_pose(const HumanoidModel& humanoid, const Body& body, const Frame& frame) {
  const SkeletonPose skeleton = skeleton_pose(body, frame);
  HumanoidPose pose;
  pose.root_translation = to_scene(skeleton.pelvis) - glm::dvec3{0, humanoid.hip_height, 0};
  auto& r = pose.rotation;
  r[index(JointId::sacroiliac)] = to_scene(skeleton.pelvis_rotation);
  r[index(JointId::vl5)] = to_scene(skeleton.trunk);
  const auto leg = [&](const LegRotations& l, JointId hip, JointId knee, JointId ankle, JointId toe) {
    r[index(hip)] = to_scene(l.hip);
    r[index(knee)] = to_scene(l.knee);
    r[index(ankle)] = to_scene(l.ankle);
    r[index(toe)] = to_scene(l.toe);
  };
  leg(skeleton.left, JointId::l_hip, JointId::l_knee, JointId::l_ankle, JointId::l_toe);
  leg(skeleton.right, JointId::r_hip, JointId::r_knee, JointId::r_ankle, JointId::r_toe);
  const glm::dvec3 across{1, 0, 0};
  const double left_arm = 0.5 * (frame.right.hip - frame.left.hip), right_arm = -left_arm;
  r[index(JointId::l_shoulder)] = glm::angleAxis(-left_arm, across);
  r[index(JointId::r_shoulder)] = glm::angleAxis(-right_arm, across);
  r[index(JointId::l_elbow)] = glm::angleAxis(-(12 * degrees + 0.4 * std::max(0.0, left_arm)), across);
  r[index(JointId::r_elbow)] = glm::angleAxis(-(12 * degrees + 0.4 * std::max(0.0, right_arm)), across);
  return pose;
}

namespace {

// Appends one key to every track.
void push_key(Timelines& t, double fraction, const glm::dvec3& root, const HumanoidPose& pose) {
  t.root.key.push_back(fraction);
  t.root.value.push_back(root);
  for (RotationTrack& track : t.rotations) {
    track.key.push_back(fraction);
    glm::dquat q = pose.rotation[index(track.joint)];
    // The same hemisphere as the previous key, so the values read as the turn the joint makes.
    if (!track.value.empty() && glm::dot(track.value.back(), q) < 0) q = -q;
    track.value.push_back(q);
  }
}

// Holds the first pose from 0 and the last to 1, and makes a single frame a still pose over the cycle.
void hold_ends(Timelines& t) {
  auto hold = [&](bool at_start) {
    const double key = at_start ? 0.0 : 1.0;
    auto put = [&](auto& keys, auto& values) {
      const auto value = at_start ? values.front() : values.back();
      keys.insert(at_start ? keys.begin() : keys.end(), key);
      values.insert(at_start ? values.begin() : values.end(), value);
    };
    put(t.root.key, t.root.value);
    for (RotationTrack& track : t.rotations) put(track.key, track.value);
    t.standing.insert(at_start ? t.standing.begin() : t.standing.end(),
                      at_start ? t.standing.front() : t.standing.back());
  };
  if (t.root.key.empty()) return;
  if (t.root.key.front() > 0.0) hold(true);
  // The engine's last frame may fall short of the duration; the last pose then holds to the end.
  if (t.root.key.back() < 1.0) hold(false);
  if (t.root.key.size() == 1) {  // a single frame at 0 and 1 at once cannot happen; kept for safety
    hold(false);
    t.root.key = {0.0, 1.0};
    for (RotationTrack& track : t.rotations) track.key = {0.0, 1.0};
  }
}

}  // namespace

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
    push_key(t, fraction, pose.root_translation, pose);
    t.standing.push_back({frame.left_contact != Contact::none, frame.right_contact != Contact::none});
  }
  hold_ends(t);
  return t;
}

glm::dvec3 evaluate(const PositionTrack& track, double fraction) {
  return interpolate(track.key, track.value, fraction);
}

glm::dquat evaluate(const RotationTrack& track, double fraction) {
  return interpolate(track.key, track.value, fraction);
}

HumanoidPose evaluate_pose(const Timelines& timelines, double fraction) {
  HumanoidPose pose;
  pose.root_translation = evaluate(timelines.root, fraction);
  for (const RotationTrack& track : timelines.rotations)
    pose.rotation[index(track.joint)] = evaluate(track, fraction);
  return pose;
}

double angle_between(const glm::dquat& a, const glm::dquat& b) {
  return 2 * std::acos(std::min(1.0, std::abs(glm::dot(a, b))));
}

namespace {

// Which keys each track keeps: the root's, then one list per rotation track, each indexed by frame.
struct KeptKeys {
  std::vector<char> root;
  std::vector<std::vector<char>> rotations;
};

// Douglas-Peucker between each two kept keys of one track (all of it when only its ends are kept), so keys
// put back elsewhere never leave a stretch above its bound. True when a key was added.
bool refine(double bound, const std::function<double(std::size_t, std::size_t, std::size_t)>& error,
            std::vector<char>& keep) {
  const std::size_t before = static_cast<std::size_t>(std::count(keep.begin(), keep.end(), 1));
  std::size_t from = 0;
  keep.front() = keep.back() = 1;
  for (std::size_t i = 1; i < keep.size(); ++i) {
    if (!keep[i]) continue;
    simplify(from, i, bound, error, keep);
    from = i;
  }
  return static_cast<std::size_t>(std::count(keep.begin(), keep.end(), 1)) != before;
}

// Each track's own interpolation error held: the root within `root_bound` (m), each joint within
// `joint_bound` (rad). For rotations the error is measured as 1 - |q . q'|, which grows with the angle
// between the two (1 - cos(angle / 2)), so no arc cosine is needed per sample. True when a key was added.
bool refine_tracks(const Timelines& full, double root_bound, double joint_bound, KeptKeys& keep) {
  const std::vector<double>& key = full.root.key;
  bool changed = refine(
      root_bound,
      [&](std::size_t a, std::size_t b, std::size_t i) {
        const double u = (key[i] - key[a]) / (key[b] - key[a]);
        const glm::dvec3 p = full.root.value[a] + (full.root.value[b] - full.root.value[a]) * u;
        return glm::length(p - full.root.value[i]);
      },
      keep.root);
  const double dot_bound = 1 - std::cos(joint_bound / 2);
  for (std::size_t r = 0; r < full.rotations.size(); ++r) {
    const std::vector<glm::dquat>& value = full.rotations[r].value;
    changed |= refine(
        dot_bound,
        [&](std::size_t a, std::size_t b, std::size_t i) {
          const double u = (key[i] - key[a]) / (key[b] - key[a]);
          return 1 - std::abs(glm::dot(slerp(value[a], value[b], u), value[i]));
        },
        keep.rotations[r]);
  }
  return changed;
}

// The rotation tracks that move the foot on `side`: the pelvis and that leg's hip, knee, ankle and toe.
std::vector<std::size_t> leg_tracks(const Timelines& full, const HumanoidModel& humanoid, Side side) {
  std::vector<std::size_t> tracks;
  for (std::size_t r = 0; r < full.rotations.size(); ++r) {
    const JointId id = full.rotations[r].joint;
    const JointModel& j = humanoid.joint(id);
    const bool leg = id == JointId::l_hip || id == JointId::l_knee || id == JointId::l_ankle ||
                     id == JointId::l_toe || id == JointId::r_hip || id == JointId::r_knee ||
                     id == JointId::r_ankle || id == JointId::r_toe;
    if ((leg && j.side == side) || id == JointId::sacroiliac) tracks.push_back(r);
  }
  return tracks;
}

HumanoidPose pose_at_key(const Timelines& full, std::size_t i) {
  HumanoidPose pose;
  pose.root_translation = full.root.value[i];
  for (const RotationTrack& track : full.rotations) pose.rotation[index(track.joint)] = track.value[i];
  return pose;
}

// Where the full timelines put the foot on `side` at every key.
std::vector<FootPoints> foot_targets(const Timelines& full, const HumanoidModel& humanoid, Side side) {
  std::vector<FootPoints> target;
  target.reserve(full.root.key.size());
  for (std::size_t i = 0; i < full.root.key.size(); ++i)
    target.push_back(foot_points(humanoid, pose_at_key(full, i), side));
  return target;
}

Timelines with_kept_keys(const Timelines& full, const KeptKeys& keep) {
  Timelines out;
  out.duration = full.duration;
  out.frames = full.frames;
  std::tie(out.root.key, out.root.value) = kept(full.root.key, full.root.value, keep.root);
  for (std::size_t r = 0; r < full.rotations.size(); ++r) {
    RotationTrack track;
    track.joint = full.rotations[r].joint;
    std::tie(track.key, track.value) =
        kept(full.rotations[r].key, full.rotations[r].value, keep.rotations[r]);
    out.rotations.push_back(std::move(track));
  }
  return out;
}

// How far the reduced foot is off, as a fraction of what it may be (above 1: too far): its distance from the
// full one over the bound for a standing or a moving foot, and how much lower any sole point is over the
// sinking bound.
double foot_error(const FootPoints& got, const FootPoints& want, bool standing, const ReductionBounds& b) {
  const double distance = std::max({glm::length(got.ankle - want.ankle), glm::length(got.heel - want.heel),
                                    glm::length(got.ball - want.ball), glm::length(got.toe - want.toe)});
  const double sink = std::max({want.heel.y - got.heel.y, want.ball.y - got.ball.y, want.toe.y - got.toe.y});
  return std::max(distance / (standing ? std::min(b.standing_foot_m, b.foot_m) : b.foot_m), sink / b.sink_m);
}

// One pass over the foot on one side: for each stretch of keys where the reduced foot is off by more than
// the bounds allow (foot_error above 1), the key at the stretch's worst frame is put back in the root and the leg's
// tracks. True when a key was put back.
bool restore_foot_keys(const Timelines& reduced, const Timelines& full, const HumanoidModel& humanoid,
                       Side side, const std::vector<FootPoints>& target, const std::vector<std::size_t>& leg,
                       const ReductionBounds& bounds, KeptKeys& keep) {
  const std::vector<double>& key = full.root.key;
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
    const bool standing = !full.standing.empty() && full.standing[i][side == Side::left ? 0 : 1];
    const double error =
        foot_error(foot_points(humanoid, evaluate_pose(reduced, key[i]), side), target[i], standing, bounds);
    if (error > 1) {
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
  const std::size_t n = full.root.key.size();
  KeptKeys keep{std::vector<char>(n, 0),
                std::vector<std::vector<char>>(full.rotations.size(), std::vector<char>(n, 0))};
  const std::array<Side, 2> sides = {Side::left, Side::right};
  std::array<std::vector<FootPoints>, 2> target;
  std::array<std::vector<std::size_t>, 2> leg;
  for (std::size_t s = 0; s < 2; ++s) {
    target[s] = foot_targets(full, humanoid, sides[s]);
    leg[s] = leg_tracks(full, humanoid, sides[s]);
  }
  ReductionBounds with_margin = bounds;
  with_margin.foot_m *= margin;
  with_margin.standing_foot_m *= margin;
  with_margin.sink_m *= margin;
  for (int pass = 0; pass < 10000; ++pass) {
    bool changed = refine_tracks(full, margin * bounds.foot_m / 2, margin * bounds.joint_rad, keep);
    Timelines reduced = with_kept_keys(full, keep);
    for (std::size_t s = 0; s < 2; ++s)
      changed |= restore_foot_keys(reduced, full, humanoid, sides[s], target[s], leg[s], with_margin, keep);
    if (!changed) return reduced;
  }
  return full;
}

}  // namespace stride::x3d
