#pragma once
// A quick verdict on one key of key reduction's rotation check (timeline.cpp, KeptTrack::reproduces) with no
// arc cosine, sine or cosine: from the chord between the two kept keys instead of the arc. Not part of the
// public API; tests/x3d/key_reduction_test.cpp holds it against the exact slerp.
//
// The check: interpolating unit quaternions a -> b (b in a's hemisphere, d = a . b) by X3D's shortest-arc slerp
// reproduces key q at fraction u when 1 - |s . q| <= bound, s the slerp at u. The normalised chord
// n = normalize(a + (b - a) u) lies on the same great circle as s, off it by an angle delta <= phi^3 / 48
// (phi = acos d, the arc; measured: at most 0.0169 phi^3 for phi <= 1, the ratio growing with phi), and
// phi^2 <= 24 / 11 (1 - d) for phi <= 1 (1 - cos phi >= phi^2 / 2 - phi^4 / 24). With beta the angle of the
// bound (cos beta = 1 - bound) and alpha the angle between n and q, the angle between s and q is within delta
// of alpha (triangle inequality on the sphere), so
//   alpha < beta - delta - margin: the key is reproduced, whatever the slerp's rounding;
//   alpha > beta + delta + margin: it is not;
// and in between the chord cannot tell (the caller then asks the slerp). The comparisons are made on
// cosines: cos(beta - g) <= cos beta + sin beta g and cos(beta + g) >= cos beta (1 - g^2 / 2) - sin beta g.
// The margin (1e-9 rad, 2e-12 in 1 - cos at the joint bound) is far above the rounding of the slerp's own
// decision (about 1e-14 in 1 - cos), so a verdict here is the slerp's verdict.

#include <cmath>
#include <glm/gtc/quaternion.hpp>

namespace stride::x3d::detail {

enum class ChordVerdict { reproduced, not_reproduced, unsure };

class ChordCheck {
 public:
  // Only arcs with 0.55 <= d <= 0.9999999 (phi under 1 rad, and not the nearly-same rotations the slerp
  // interpolates linearly: timeline.cpp's rule), and bounds under 0.5 (beta under 60 degrees: the cosine
  // bounds above need cos beta >= 0).
  static bool applies(double d, double bound) { return d >= 0.55 && d <= 0.9999999 && bound < 0.5; }

  // `a`, `b`: unit quaternions, `b` in a's hemisphere, `d` = dot(a, b) with applies(d); `bound` as above.
  ChordCheck(const glm::dquat& a, const glm::dquat& b, double d, double bound) : a_(a), delta_(b - a) {
    const double phi_squared = 24.0 / 11.0 * (1 - d) * (1 + 1e-6);
    const double chord_off = phi_squared * std::sqrt(phi_squared) / 48 * 1.01;  // delta, rounded up
    const double g = chord_off + 1e-9;
    const double cos_beta = 1 - bound, sin_beta = std::sqrt(bound * (2 - bound));
    const double reproduced_above = cos_beta + sin_beta * g + 1e-13;
    const double not_reproduced_below = cos_beta * (1 - g * g / 2) - sin_beta * g - 1e-13;
    reproduced_above_squared_ = reproduced_above * reproduced_above;
    not_reproduced_below_squared_ =
        not_reproduced_below > 0 ? not_reproduced_below * not_reproduced_below : -1;
  }

  // cos alpha = |n . q| / |n| against the thresholds, all squared (none is negative): no square root or
  // division a key.
  ChordVerdict at(double u, const glm::dquat& q) const {
    const glm::dquat n = a_ + delta_ * u;
    const double along = glm::dot(n, q), length_squared = glm::dot(n, n);
    const double along_squared = along * along;
    if (along_squared > reproduced_above_squared_ * length_squared) return ChordVerdict::reproduced;
    if (along_squared < not_reproduced_below_squared_ * length_squared) return ChordVerdict::not_reproduced;
    return ChordVerdict::unsure;
  }

 private:
  glm::dquat a_, delta_;
  double reproduced_above_squared_ = 4, not_reproduced_below_squared_ = -1;
};

}  // namespace stride::x3d::detail
