#pragma once
// Per-frame checks of a synthesised walk, shared by the engine and planner tests:
//   no sole point below the terrain by more than 1 mm; a foot in flat contact keeps heel and toe where they
//   were set down (0.5 mm), one on its toe keeps the toe, one on its heel (the heel rocker) the heel; no joint outside its range; no joint angle changes
//   by more than 10 degrees from one frame to the next (at 30 fps). Returns a list of failures, empty when
//   the walk is sound.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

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
  struct Anchor {
    Contact contact = Contact::none;
    glm::dvec2 heel{0}, toe{0};
  };
  Anchor anchors[2];
  for (std::size_t k = 0; k < motion.frames.size(); ++k) {
    const Frame& f = motion.frames[k];
    for (Foot foot : {Foot::left, Foot::right}) {
      const LegPoints p = frame_leg(body, f, foot);
      const double sink = std::min(terrain.clearance(p.heel), terrain.clearance(p.toe));
      const double sole = terrain.lowest_clearance(p.heel, p.toe);
      if (std::min(sink, sole) < -limits.sink)
        fail(k, "sole below the terrain by (m)", -std::min(sink, sole));
      const LegAngles& a = f.leg(foot);
      if (!within_limits(body, a))
        fail(k, (std::string(to_string(foot)) + " " + limit_violation(body, a)).c_str(), 0);
      Anchor& anchor = anchors[foot == Foot::left ? 0 : 1];
      const Contact c = f.contact(foot);
      // The points a contact holds still: flat both heel and toe, toe the toe tip, heel the heel.
      auto holds_heel = [](Contact x) { return x == Contact::flat || x == Contact::heel; };
      auto holds_toe = [](Contact x) { return x == Contact::flat || x == Contact::toe; };
      if (c == Contact::none) {
        anchor.contact = Contact::none;
      } else if (anchor.contact == Contact::none) {
        anchor = {c, p.heel, p.toe};  // a new contact: from here on this is where the foot must stay
      } else {
        // Held points must stay; at a change of contact (heel rise, heel rocker, forefoot landing), the points
        // both contacts hold.
        const bool heel = holds_heel(c) && holds_heel(anchor.contact);
        const bool toe = holds_toe(c) && holds_toe(anchor.contact);
        const double moved = std::max(heel ? glm::length(p.heel - anchor.heel) : 0.0,
                                      toe ? glm::length(p.toe - anchor.toe) : 0.0);
        if (moved > limits.slide)
          fail(k, (std::string(to_string(foot)) + " stance foot slid (m)").c_str(), moved);
        if (c != anchor.contact) anchor = {c, p.heel, p.toe};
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
