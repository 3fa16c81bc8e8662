#include "stride/x3d/timeline.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <optional>

#include "chord_check.hpp"
#include "stride/plane_walk.hpp"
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

// The arms turn about the scene's +X.
const glm::dvec3 arm_axis{1, 0, 0};

// The elbow's bend for an arm's swing: 12 degrees, and 0.4 of the swing forward. An arm swung back (half the
// frames) has the resting bend, turned once.
glm::dquat elbow_turn(double arm) {
  static const glm::dquat resting = glm::angleAxis(-(12 * degrees + 0.4 * 0.0), arm_axis);
  return arm > 0 ? glm::angleAxis(-(12 * degrees + 0.4 * arm), arm_axis) : resting;
}

}  // namespace

glm::dvec3 to_scene(glm::dvec3 e) { return {e.y, e.z, e.x}; }
glm::dquat to_scene(const glm::dquat& q) { return glm::dquat{q.w, q.y, q.z, q.x}; }

SkeletonPose walk_pose(const Body& body, const Motion& motion, std::size_t k, const PathTerrain* laid) {
  return laid ? pose_on_path(body, motion, k, *laid) : skeleton_pose(body, motion.frames[k]);
}

HumanoidPose scene_pose(const HumanoidModel& humanoid, const Body& body, const Frame& frame) {
  return scene_pose(humanoid, skeleton_pose(body, frame), frame);
}

HumanoidPose scene_pose(const HumanoidModel& humanoid, const SkeletonPose& skeleton, const Frame& frame) {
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
  const double left_arm = 0.5 * (frame.right.hip - frame.left.hip), right_arm = -left_arm;
  const glm::dquat left_shoulder = glm::angleAxis(-left_arm, arm_axis);
  r[index(JointId::l_shoulder)] = left_shoulder;
  // The right arm swings the other way: the same turn reversed (angleAxis of -angle, whose sine is the
  // negated sine and cosine the same), with no sine or cosine of its own.
  r[index(JointId::r_shoulder)] = glm::conjugate(left_shoulder);
  r[index(JointId::l_elbow)] = elbow_turn(left_arm);
  r[index(JointId::r_elbow)] = elbow_turn(right_arm);
  return pose;
}

namespace {

// Appends one key to every track.
void push_key(Timelines& t, double fraction, const glm::dvec3& root, const HumanoidPose& pose) {
  t.root.key.push_back(fraction);
  t.root.value.push_back(root);
  for (RotationTrack& track : t.rotations) {
    track.key.push_back(fraction);
    const glm::dquat& q = pose.rotation[index(track.joint)];
    // The same hemisphere as the previous key, so the values read as the turn the joint makes. Multiplied
    // by the sign (exactly -q or q) rather than negated in place: the negation went through memory in
    // halves and the copy into the track read it back whole, a stall (no store forwarding) a key.
    const double sign = !track.value.empty() && glm::dot(track.value.back(), q) < 0 ? -1.0 : 1.0;
    track.value.push_back(q * sign);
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

Timelines sample_timelines(const HumanoidModel& humanoid, const Body& body, const Motion& motion,
                           const PathTerrain* laid) {
  Timelines t;
  t.duration = motion.duration;
  t.rotations.resize(moving_joints.size());
  for (std::size_t j = 0; j < moving_joints.size(); ++j) t.rotations[j].joint = moving_joints[j];
  const std::size_t keys = motion.frames.size() + 2;  // a key per frame and perhaps one held at each end
  t.root.key.reserve(keys);
  t.root.value.reserve(keys);
  for (RotationTrack& track : t.rotations) {
    track.key.reserve(keys);
    track.value.reserve(keys);
  }
  t.standing.reserve(keys);
  double last_time = -1;
  for (std::size_t k = 0; k < motion.frames.size(); ++k) {
    const Frame& frame = motion.frames[k];
    if (t.frames > 0 && frame.time <= last_time) continue;
    last_time = frame.time;
    ++t.frames;
    const double fraction = std::clamp(motion.duration > 0 ? frame.time / motion.duration : 0.0, 0.0, 1.0);
    const HumanoidPose pose = scene_pose(humanoid, walk_pose(body, motion, k, laid), frame);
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

// Shortest-arc slerp between two keys (X3D's rule, as slerp() above), evaluated at ascending fractions with no
// sine or cosine per sample where the samples are evenly spaced (frames at a fixed rate): the rotation is
// cos(t) a + sin(t) e (e the unit quaternion orthogonal to a in the plane of a and b, t from 0 to the angle
// between them), and each sample turns the last one on by the step between them, whose cosine and sine are
// computed once while the step stays the same. Rounding drifts by about 1e-16 a step.
class ArcSampler {
 public:
  ArcSampler(const glm::dquat& a, glm::dquat b, double key_a, double key_b)
      : a_(a), key_a_(key_a), span_(key_b - key_a) {
    double d = glm::dot(a, b);
    if (d < 0) {
      b = -b;
      d = -d;
    }
    b_ = b;
    nearly_same_ = d > 0.9999999;  // as slerp(): linear, then normalised
    if (!nearly_same_) {
      theta_ = std::acos(d);
      e_ = glm::normalize(b - a * d);
    }
  }
  glm::dquat at(double key) {
    const double u = span_ > 0 ? (key - key_a_) / span_ : 1.0;
    if (nearly_same_) return glm::normalize(a_ + (b_ - a_) * u);
    const double step = u * theta_ - angle_;
    if (std::abs(step - step_) > 1e-13) {
      step_ = step;
      step_cos_ = std::cos(step);
      step_sin_ = std::sin(step);
    }
    const double c = cos_ * step_cos_ - sin_ * step_sin_, s = sin_ * step_cos_ + cos_ * step_sin_;
    cos_ = c;
    sin_ = s;
    angle_ += step_;
    return a_ * cos_ + e_ * sin_;
  }

 private:
  glm::dquat a_, b_, e_{1, 0, 0, 0};
  double key_a_, span_, theta_ = 0;
  bool nearly_same_ = false;
  double angle_ = 0, cos_ = 1, sin_ = 0;            // the last sample's angle from a, its cosine and sine
  double step_ = -1, step_cos_ = 1, step_sin_ = 0;  // the last step's angle, its cosine and sine
};

// One track of the full timelines and which of its keys the reduced track keeps, with its own bound: the
// root's position within `bound` m, a rotation within 1 - |q . q'| <= `bound` (1 - cos(angle / 2): no arc
// cosine per sample).
struct KeptTrack {
  const std::vector<double>* key = nullptr;
  const std::vector<glm::dvec3>* position = nullptr;  // the root, or
  const std::vector<glm::dquat>* rotation = nullptr;  // a joint
  double bound = 0;
  std::vector<char> keep;

  std::size_t previous_kept(std::size_t i) const {
    while (i > 0 && !keep[i]) --i;
    return i;
  }
  std::size_t next_kept(std::size_t i) const {
    while (i + 1 < keep.size() && !keep[i]) ++i;
    return i;
  }
  // True when interpolating from key a to key b reproduces every key between within the bound.
  bool reproduces(std::size_t a, std::size_t b) const {
    const std::vector<double>& k = *key;
    if (position) {
      const glm::dvec3 pa = (*position)[a], delta = (*position)[b] - pa;
      const double span = k[b] - k[a];
      for (std::size_t i = a + 1; i < b; ++i) {
        const glm::dvec3 p = pa + delta * ((k[i] - k[a]) / span);
        if (glm::length(p - (*position)[i]) > bound) return false;
      }
      return true;
    }
    if (b <= a + 1) return true;
    if (b == a + 2) {
      if (const std::optional<bool> within = midpoint_within(a)) return *within;
    }
    if (const std::optional<bool> within = chord_within(a, b)) return *within;
    ArcSampler arc((*rotation)[a], (*rotation)[b], k[a], k[b]);
    for (std::size_t i = a + 1; i < b; ++i) {
      if (1 - std::abs(glm::dot(arc.at(k[i]), (*rotation)[i])) > bound) return false;
    }
    return true;
  }
  // reproduces() for rotations decided from the chord between keys a and b (chord_check.hpp: no arc cosine,
  // sine or cosine), or nothing when the chord cannot tell for some key between and no key is surely off.
  std::optional<bool> chord_within(std::size_t a, std::size_t b) const {
    const std::vector<double>& k = *key;
    const glm::dquat& first = (*rotation)[a];
    glm::dquat last = (*rotation)[b];
    double d = glm::dot(first, last);
    if (d < 0) {  // as ArcSampler: the shortest arc
      last = -last;
      d = -d;
    }
    if (!detail::ChordCheck::applies(d, bound)) return std::nullopt;
    const detail::ChordCheck chord(first, last, d, bound);
    const double span = k[b] - k[a];
    bool all_reproduced = true;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double u = span > 0 ? (k[i] - k[a]) / span : 1.0;  // as ArcSampler::at
      const detail::ChordVerdict verdict = chord.at(u, (*rotation)[i]);
      if (verdict == detail::ChordVerdict::not_reproduced) return false;
      if (verdict == detail::ChordVerdict::unsure) all_reproduced = false;
    }
    if (all_reproduced) return true;
    return std::nullopt;
  }
  // Whether interpolating from key a to key a + 2 reproduces key a + 1 within the bound, decided without a sine
  // or cosine where key a + 1 lies halfway (frames at a fixed rate): the slerp there is the normalised sum of
  // the two ends, and it is off the slerp at the key's own fraction u by at most |u - 1/2| times the arc
  // (at most pi/2), so the answer is that of the slerp unless the error is within that much (and the
  // rounding) of the bound; then nothing, and the slerp decides.
  std::optional<bool> midpoint_within(std::size_t a) const {
    const std::vector<double>& k = *key;
    const double u = (k[a + 1] - k[a]) / (k[a + 2] - k[a]);
    const double off_halfway = std::abs(u - 0.5);
    if (!(off_halfway < 1e-9)) return std::nullopt;
    const glm::dquat& first = (*rotation)[a];
    glm::dquat last = (*rotation)[a + 2];
    if (glm::dot(first, last) < 0) last = -last;
    const double error = 1 - std::abs(glm::dot(glm::normalize(first + last), (*rotation)[a + 1]));
    const double doubt = 2 * off_halfway + 1e-14;
    if (std::abs(error - bound) <= doubt) return std::nullopt;
    return error < bound;
  }
  // Keeps keys between the kept keys `from` and `to` until every stretch reproduces its keys: greedily the
  // furthest key each stretch can reach, found by doubling then halving, so the work is about the stretch's
  // length times the log of a kept stretch's length (linear in the frames).
  void fill(std::size_t from, std::size_t to) {
    std::size_t a = from;
    while (a < to) {
      std::size_t good = a + 1, bad = to + 1;
      for (std::size_t step = 2;; step *= 2) {
        const std::size_t next = std::min(a + step, to);
        if (!reproduces(a, next)) {
          bad = next;
          break;
        }
        good = next;
        if (next == to) break;
      }
      while (bad <= to && bad - good > 1) {
        const std::size_t middle = good + (bad - good) / 2;
        (reproduces(a, middle) ? good : bad) = middle;
      }
      keep[good] = 1;
      a = good;
    }
  }
  // fill() between each two kept keys.
  void fill_between_kept() {
    std::size_t from = 0;
    for (std::size_t i = 1; i < keep.size(); ++i) {
      if (!keep[i]) continue;
      fill(from, i);
      from = i;
    }
  }
  // Keeps key i and re-checks the two stretches it splits. Returns the stretch that changed.
  std::pair<std::size_t, std::size_t> put_back(std::size_t i) {
    const std::size_t from = previous_kept(i), to = next_kept(i);
    keep[i] = 1;
    fill(from, i);
    fill(i, to);
    return {from, to};
  }
};

// Evaluates one kept track at successive keys (ascending) of the full timelines, from a segment to the next.
class TrackCursor {
 public:
  TrackCursor(const KeptTrack& track, std::size_t first) : t_(track) { start(t_.previous_kept(first)); }
  glm::dquat rotation(std::size_t i) {
    advance(i);
    if (i == a_) return (*t_.rotation)[a_];
    if (i == b_) return (*t_.rotation)[b_];
    if (!arc_) arc_.emplace((*t_.rotation)[a_], (*t_.rotation)[b_], (*t_.key)[a_], (*t_.key)[b_]);
    return arc_->at((*t_.key)[i]);
  }
  glm::dvec3 position(std::size_t i) {
    advance(i);
    const std::vector<double>& k = *t_.key;
    const glm::dvec3 pa = (*t_.position)[a_];
    if (b_ == a_) return pa;
    return pa + ((*t_.position)[b_] - pa) * ((k[i] - k[a_]) / (k[b_] - k[a_]));
  }

 private:
  void start(std::size_t a) {
    a_ = a;
    b_ = a + 1 < t_.keep.size() ? t_.next_kept(a + 1) : a;
    arc_.reset();  // made when a key inside the segment is asked for (most kept segments have none)
  }
  void advance(std::size_t i) {
    while (i > b_ && b_ > a_) start(b_);
  }
  const KeptTrack& t_;
  std::size_t a_ = 0, b_ = 0;
  std::optional<ArcSampler> arc_;
};

// The rotation tracks that move the foot on `side`, in order from the pelvis: sacroiliac, hip, knee, ankle,
// toe.
std::array<std::size_t, 5> leg_tracks(const Timelines& full, Side side) {
  const bool left = side == Side::left;
  const std::array<JointId, 5> chain = {
      JointId::sacroiliac, left ? JointId::l_hip : JointId::r_hip, left ? JointId::l_knee : JointId::r_knee,
      left ? JointId::l_ankle : JointId::r_ankle, left ? JointId::l_toe : JointId::r_toe};
  std::array<std::size_t, 5> tracks{};
  for (std::size_t c = 0; c < chain.size(); ++c) {
    for (std::size_t r = 0; r < full.rotations.size(); ++r) {
      if (full.rotations[r].joint == chain[c]) tracks[c] = r;
    }
  }
  return tracks;
}

// The joint centres on the way to one foot (root, pelvis, hip, knee, ankle, toe) and its heel and toe-tip
// sites, read from the humanoid once. Forward kinematics as foot_points() does it: a joint's centre stays
// where its parent puts it, J_k = J_(k-1) + R_(k-1) (c_k - c_(k-1)), R_k = R_(k-1) q_k.
struct FootChain {
  std::array<glm::dvec3, 6> centre{};
  glm::dvec3 heel{0}, toe_tip{0};
  FootChain(const HumanoidModel& humanoid, Side side) {
    const bool left = side == Side::left;
    const std::array<JointId, 6> chain = {JointId::humanoid_root,
                                          JointId::sacroiliac,
                                          left ? JointId::l_hip : JointId::r_hip,
                                          left ? JointId::l_knee : JointId::r_knee,
                                          left ? JointId::l_ankle : JointId::r_ankle,
                                          left ? JointId::l_toe : JointId::r_toe};
    for (std::size_t i = 0; i < chain.size(); ++i) centre[i] = humanoid.joint(chain[i]).center;
    heel = humanoid.joint(chain[4]).segment.sites.at(0).position;
    toe_tip = humanoid.toe_tip[left ? 0 : 1];
  }
  // `r`: the pelvis, hip, knee, ankle and toe rotations; the root turns by the identity.
  FootPoints at(const glm::dvec3& root, const std::array<glm::dquat, 5>& r) const {
    glm::dvec3 joint = root + centre[1];
    glm::dquat turn = r[0];
    for (std::size_t k = 2; k <= 4; ++k) {
      joint += turn * (centre[k] - centre[k - 1]);
      turn = turn * r[k - 1];
    }
    FootPoints f;
    f.ankle = joint;
    f.heel = joint + turn * (heel - centre[4]);
    f.ball = joint + turn * (centre[5] - centre[4]);
    f.toe = f.ball + (turn * r[4]) * (toe_tip - centre[5]);
    return f;
  }
};

double squared(const glm::dvec3& v) { return glm::dot(v, v); }

// How far the reduced foot is off, as a fraction of what it may be (above 1: too far): its distance from the
// full one over the bound for a standing or a moving foot, and how much lower any sole point is over the
// sinking bound.
double foot_error(const FootPoints& got, const FootPoints& want, bool standing, const ReductionBounds& b) {
  const double distance = std::sqrt(std::max({squared(got.ankle - want.ankle), squared(got.heel - want.heel),
                                              squared(got.ball - want.ball), squared(got.toe - want.toe)}));
  const double sink = std::max({want.heel.y - got.heel.y, want.ball.y - got.ball.y, want.toe.y - got.toe.y});
  return std::max(distance / (standing ? std::min(b.standing_foot_m, b.foot_m) : b.foot_m), sink / b.sink_m);
}

// One foot's check: the stretches of keys still to check.
struct FootCheck {
  Side side = Side::left;
  FootChain chain;
  std::array<std::size_t, 5> leg{};  // rotation tracks from the pelvis to the toe
  // Per key: 1 where the foot is still to be checked. Marked a stretch at a time and read back as runs:
  // the same stretches a sorted list of the ranges, overlapping or touching ones merged, gave, with no sort.
  std::vector<char> to_check;
  bool pending = false;  // some key is marked
  void mark(std::pair<std::size_t, std::size_t> keys) {
    std::fill(to_check.begin() + static_cast<std::ptrdiff_t>(keys.first),
              to_check.begin() + static_cast<std::ptrdiff_t>(keys.second) + 1, char{1});
    pending = true;
  }
  // The marked runs [first, last], unmarked.
  std::vector<std::pair<std::size_t, std::size_t>> take_runs() {
    std::vector<std::pair<std::size_t, std::size_t>> runs;
    for (std::size_t i = 0; i < to_check.size(); ++i) {
      if (!to_check[i]) continue;
      std::size_t last = i;
      while (last + 1 < to_check.size() && to_check[last + 1]) ++last;
      std::fill(to_check.begin() + static_cast<std::ptrdiff_t>(i),
                to_check.begin() + static_cast<std::ptrdiff_t>(last) + 1, char{0});
      runs.emplace_back(i, last);
      i = last;
    }
    pending = false;
    return runs;
  }
  // Where the full timelines put the foot at key i. Worked out again at each check rather than kept for every
  // key: a table of them was half a megabyte of fresh memory a scene, whose first touch cost more than the
  // forward kinematics of the keys checked again.
  FootPoints target(const Timelines& full, std::size_t i) const {
    std::array<glm::dquat, 5> turns;
    for (std::size_t c = 0; c < leg.size(); ++c) turns[c] = full.rotations[leg[c]].value[i];
    return chain.at(full.root.value[i], turns);
  }
  // True when the root and every leg track keep key i: the foot is where the full timelines put it.
  bool exact(const KeptTrack& root, const std::vector<KeptTrack>& rotations, std::size_t i) const {
    if (!root.keep[i]) return false;
    for (std::size_t r : leg) {
      if (!rotations[r].keep[i]) return false;
    }
    return true;
  }
};

// The foot's error at keys first..last of the reduced timelines (root and leg tracks as kept).
std::vector<double> foot_errors(const FootCheck& foot, const KeptTrack& root,
                                const std::vector<KeptTrack>& rotations, const Timelines& full,
                                const ReductionBounds& bounds, std::size_t first, std::size_t last) {
  TrackCursor root_at(root, first);
  std::vector<TrackCursor> chain;
  chain.reserve(foot.leg.size());
  for (std::size_t r : foot.leg) chain.emplace_back(rotations[r], first);
  std::array<glm::dquat, 5> turns;
  std::vector<double> errors;
  errors.reserve(last - first + 1);
  const std::size_t s = foot.side == Side::left ? 0 : 1;
  for (std::size_t i = first; i <= last; ++i) {
    if (foot.exact(root, rotations, i)) {  // every track on the way to the foot has its key here
      errors.push_back(0);
      continue;
    }
    const glm::dvec3 root_translation = root_at.position(i);
    for (std::size_t c = 0; c < chain.size(); ++c) turns[c] = chain[c].rotation(i);
    const bool standing = !full.standing.empty() && full.standing[i][s];
    errors.push_back(
        foot_error(foot.chain.at(root_translation, turns), foot.target(full, i), standing, bounds));
  }
  return errors;
}

// Which keys of `full` (more than two) reduce_keys keeps: the root's, then each rotation track's.
struct KeysKept {
  std::vector<char> root;
  std::vector<std::vector<char>> rotations;
};

KeysKept keys_kept(const Timelines& full, const HumanoidModel& humanoid, const ReductionBounds& bounds) {
  constexpr double margin = 0.95;  // room for the writers' text rounding
  const std::size_t n = full.root.key.size();
  const std::vector<double>& key = full.root.key;
  // Each track on its own first: the root within half the foot bound, each joint within the joint bound.
  KeptTrack root{&key, &full.root.value, nullptr, margin * bounds.foot_m / 2, std::vector<char>(n, 0)};
  std::vector<KeptTrack> rotations;
  const double dot_bound = 1 - std::cos(margin * bounds.joint_rad / 2);
  for (const RotationTrack& track : full.rotations)
    rotations.push_back({&key, nullptr, &track.value, dot_bound, std::vector<char>(n, 0)});
  // A standing foot keeps every key of the root, the pelvis and its leg: held to 0.25 mm through five joints
  // interpolated each on its own, it needs nearly all of them anyway (a search kept 98-100 % of the root's,
  // the pelvis's and the hip's keys at 30 fps, and more keys at 60 fps), and the search for the few it could
  // drop cost three times the rest of the reduction.
  if (!full.standing.empty()) {
    for (std::size_t s = 0; s < 2; ++s) {
      const auto leg = leg_tracks(full, s == 0 ? Side::left : Side::right);
      for (std::size_t i = 0; i < n; ++i) {
        if (!full.standing[i][s]) continue;
        root.keep[i] = 1;
        for (std::size_t r : leg) rotations[r].keep[i] = 1;
      }
    }
  }
  for (KeptTrack* track : [&] {
         std::vector<KeptTrack*> all{&root};
         for (KeptTrack& r : rotations) all.push_back(&r);
         return all;
       }()) {
    track->keep.front() = track->keep.back() = 1;
    track->fill_between_kept();
  }
  // Then the feet: wherever one is off by more than its bound, the key at the worst frame of that stretch is
  // put back in the root and that leg's tracks, and the stretches those keys change are checked again (for
  // both feet where the root or the pelvis changed), until no foot is off. Every key put back makes the foot
  // exact at its frame, so this ends.
  ReductionBounds with_margin = bounds;
  with_margin.foot_m *= margin;
  with_margin.standing_foot_m *= margin;
  with_margin.sink_m *= margin;
  std::array<FootCheck, 2> feet{FootCheck{Side::left, FootChain(humanoid, Side::left), {}, {}},
                                FootCheck{Side::right, FootChain(humanoid, Side::right), {}, {}}};
  for (FootCheck& foot : feet) {
    foot.leg = leg_tracks(full, foot.side);
    foot.to_check.assign(n, 0);
    foot.mark({0, n - 1});
  }
  while (feet[0].pending || feet[1].pending) {
    for (std::size_t s = 0; s < 2; ++s) {
      const auto ranges = feet[s].take_runs();
      std::vector<std::size_t> worst_keys;
      for (const auto& [first, last] : ranges) {
        const std::vector<double> errors =
            foot_errors(feet[s], root, rotations, full, with_margin, first, last);
        std::size_t run_worst = n;
        double run_error = 0;
        for (std::size_t i = 0; i <= errors.size(); ++i) {
          if (i < errors.size() && errors[i] > 1) {
            if (errors[i] > run_error) {
              run_error = errors[i];
              run_worst = first + i;
            }
          } else if (run_worst != n) {
            worst_keys.push_back(run_worst);
            run_worst = n;
            run_error = 0;
          }
        }
      }
      for (std::size_t i : worst_keys) {
        auto recheck = [&](std::pair<std::size_t, std::size_t> changed, bool both) {
          feet[s].mark(changed);
          if (both) feet[1 - s].mark(changed);
        };
        recheck(root.put_back(i), true);
        for (std::size_t c = 0; c < feet[s].leg.size(); ++c)
          recheck(rotations[feet[s].leg[c]].put_back(i), c == 0);  // the pelvis moves both feet
      }
    }
  }
  KeysKept out;
  out.root = std::move(root.keep);
  for (KeptTrack& track : rotations) out.rotations.push_back(std::move(track.keep));
  return out;
}

// The kept keys and values moved to the front of their vectors, the rest cut off.
template <class T>
void keep_in_place(std::vector<double>& key, std::vector<T>& value, const std::vector<char>& keep) {
  std::size_t kept_count = 0;
  for (std::size_t i = 0; i < key.size(); ++i) {
    if (!keep[i]) continue;
    key[kept_count] = key[i];
    value[kept_count] = value[i];
    ++kept_count;
  }
  key.resize(kept_count);
  value.resize(kept_count);
}

}  // namespace

Timelines reduce_keys(const Timelines& full, const HumanoidModel& humanoid, const ReductionBounds& bounds) {
  return reduce_keys(Timelines(full), humanoid, bounds);
}

Timelines reduce_keys(Timelines&& full, const HumanoidModel& humanoid, const ReductionBounds& bounds) {
  if (full.root.key.size() <= 2) return std::move(full);
  const KeysKept keep = keys_kept(full, humanoid, bounds);
  Timelines out = std::move(full);
  keep_in_place(out.root.key, out.root.value, keep.root);
  for (std::size_t r = 0; r < out.rotations.size(); ++r)
    keep_in_place(out.rotations[r].key, out.rotations[r].value, keep.rotations[r]);
  out.standing.clear();
  return out;
}

}  // namespace stride::x3d
