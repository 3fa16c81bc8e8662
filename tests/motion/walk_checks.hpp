#pragma once
// Per-frame checks of a synthesised walk, shared by the engine and planner tests:
//   no sole point (heel, ball, toe tip of skeleton_points, and the sole between them) below the terrain by more
//   than 1 mm; a foot in flat contact keeps heel, ball and toe where they were set down (0.5 mm), one on its toe
//   keeps the toe tip, one on its heel (the heel rocker) the heel, one on its ball (the forefoot rocker) the
//   ball and toe tip; no joint outside its range; no joint angle changes
//   by more than 10 degrees from one frame to the next (at 30 fps). Returns a list of failures, empty when
//   the walk is sound.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "stride/skeleton.hpp"
#include "stride/stride.hpp"

namespace stride::testing {

struct WalkCheckLimits {
  double sink = 0.001;         // m
  double slide = 0.0005;       // m
  double jump = 10 * degrees;  // rad between consecutive frames
};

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
      if (k > 0) {
        const LegAngles& b = motion.frames[k - 1].leg(foot);
        const double jump =
            std::max({std::abs(a.hip - b.hip), std::abs(a.knee - b.knee), std::abs(a.ankle - b.ankle)});
        if (jump > limits.jump)
          fail(k, (std::string(to_string(foot)) + " joint angle jump (deg)").c_str(), jump / degrees);
      }
    }
  }
  return failures;
}

inline std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

}  // namespace stride::testing
