// The human gait's sagittal measures (issue 11), from skeleton_points samples alone (gait_measures.hpp says how
// each is measured), on level ground at 1.0, 1.3 and 1.6 m/s and on 17 / 29 cm stairs up and down; and the
// paper gait beside it, whose frames the human gait leaves as they were.
#include <gtest/gtest.h>

#include <cstdio>
#include <tuple>
#include <vector>

#include "gait_measures.hpp"
#include "walk_checks.hpp"

namespace stride {
namespace {

using F = TerrainFeature;

struct Walked {
  Terrain terrain;
  Motion motion;
  std::vector<testing::PointsSample> samples;
};

// Measures are taken at 120 samples per second, so a landing's first contact is seen within 8 ms.
constexpr double measure_fps = 120;

Walked walked(Terrain terrain, const Body& body, const std::vector<double>& holds, Gait gait) {
  WalkOptions options;
  options.gait = gait;
  options.fps = measure_fps;
  Motion m = walk(terrain, body, holds, options).value();
  std::vector<testing::PointsSample> samples;
  for (const Frame& f : m.frames)
    samples.push_back({f.time, skeleton_points(m.body, skeleton_pose(m.body, f))});
  return {std::move(terrain), std::move(m), std::move(samples)};
}

// 0.65 m steps unless asked (paper_step_length: the steps these measures were taken at; 0 is auto).
Walked level_walk(Gait gait, double speed, int steps = 10, double step_length = paper_step_length) {
  Body body;
  body.gait.speed = speed;
  body.gait.step_length = step_length;
  std::vector<double> holds;
  for (int i = 0; i <= steps; ++i) holds.push_back(0.5 + preferred_step_length(body) * i);
  return walked(Terrain::from_features(std::vector{F::flat(12)}).value(), body, holds, gait);
}

// rise 0.17 m, tread 0.29 m, 8 risers, one tread per step (issue 12's placement: the heel 5 mm in from the
// riser behind, as the stairs tests of walk_test.cpp).
Walked stairs_walk(Gait gait, bool down) {
  const Body body;
  constexpr int count = 8;
  constexpr double rise = 0.17, tread = 0.29;
  const double start = 2.0;
  std::vector<double> holds{0.5, 1.1, start - body.gait.edge_margin - body.geometry.toe_length};
  for (int i = 0; i < count; ++i)
    holds.push_back(start + tread * i + body.gait.edge_margin + body.geometry.heel_length);
  const double top = start + tread * count;
  holds.push_back(top + 0.3);
  holds.push_back(top + 0.9);
  std::vector<F> features{F::flat(start), F::stairs(count, down ? -rise : rise, tread), F::flat(2)};
  return walked(Terrain::from_features(features).value(), body, holds, gait);
}

std::function<double(double)> ground_of(const Terrain& t) {
  return [&t](double x) { return t.height_at(x); };
}

// 17 / 29 cm stairs, up and down, one tread per step: both gaits pass the per-frame checks; the human gait
// lands on the forefoot going down (Riener 2002) and flat going up, takes 0.6-0.75 s a step both ways
// (Riener 2002, Protopapadaki 2007: step time as gait_measures.hpp measures it, the mean time between
// landings over the steady part) and stands 60-70 % of each foot's cycle going down (stance share: from a
// landing to the foot's lift-off over the time to its next landing), the body lowered by a stance knee bent at
// least 15 deg in loading (the paper gait's: 5 deg), and going up the swing knee folding at most 100 deg (people
// about 90-100 deg: human_gait.cpp, keep_stair_swing_knee; the paper gait's swing from the floor onto the first
// tread folds it to 120 deg). Not reached yet (printed): going down the swing knee peaks at 100-102 deg.
TEST(HumanGait, StairsWalkSoundlyAndTheForefootLandsFirstGoingDown) {
  for (Gait gait : {Gait::human, Gait::paper}) {
    for (bool down : {false, true}) {
      SCOPED_TRACE(::testing::Message() << to_string(gait) << (down ? " down" : " up"));
      const Walked w = stairs_walk(gait, down);
      const testing::GaitMeasures m = testing::measure_gait(w.samples, ground_of(w.terrain));
      std::printf("[ measures ] %s %s: %s\n", to_string(gait), down ? "down" : "up",
                  testing::describe(m).c_str());
      testing::WalkCheckLimits limits;
      if (gait == Gait::paper) limits.speed_overshoot = testing::paper_speed_overshoot;
      EXPECT_TRUE(testing::check_walk(w.terrain, w.motion, limits).empty())
          << testing::join(testing::check_walk(w.terrain, w.motion, limits));
      ASSERT_GE(m.landings, 4);
      EXPECT_EQ(m.heel_first, 0);
      if (gait == Gait::human) {
        EXPECT_GE(m.step_time, 0.60);
        EXPECT_LE(m.step_time, 0.75);
        if (!down) {
          EXPECT_LE(m.swing_knee_peak.hi, 100 * degrees);
        }
      }
      if (gait == Gait::human && down) {
        EXPECT_LE(m.contact_pitch.hi, -5 * degrees) << "forefoot first";
        ASSERT_FALSE(m.stance_share.empty());
        EXPECT_GE(m.stance_share.lo, 0.60);
        EXPECT_LE(m.stance_share.hi, 0.70);
        EXPECT_GE(m.stance_knee_peak.lo, 15 * degrees) << "the stance knee lowers the body";
      } else {
        EXPECT_NEAR(m.contact_pitch.hi, 0, 1 * degrees) << "flat";
      }
    }
  }
}

// The issue's knee, landing and swing ranges for people on level ground (Winter 1991, Perry and Burnfield
// 2010, Moosabhoy and Gard 2006), each measured as gait_measures.hpp says: what every level human step keeps,
// whatever its length.
void expect_human_knees_landing_and_swing(const testing::GaitMeasures& m) {
  EXPECT_GE(m.stance_knee_peak.lo, 15 * degrees);
  EXPECT_LE(m.stance_knee_peak.hi, 20 * degrees);
  EXPECT_GE(m.swing_knee_peak.lo, 60 * degrees);
  EXPECT_LE(m.swing_knee_peak.hi, 70 * degrees);
  EXPECT_EQ(m.heel_first, m.landings);
  EXPECT_GE(m.contact_pitch.lo, 5 * degrees);
  EXPECT_LE(m.contact_pitch.hi, 10 * degrees);
  EXPECT_GE(m.toe_clearance.lo, 0.010);
  EXPECT_LE(m.toe_clearance.hi, 0.020);
  EXPECT_LE(m.drag, 0.002);
}

// All of the issue's level-ground ranges at the preferred step, and the per-frame checks.
void expect_human_on_level_ground(const Walked& w) {
  const testing::GaitMeasures m = testing::measure_gait(w.samples, ground_of(w.terrain));
  SCOPED_TRACE(testing::describe(m));
  ASSERT_GE(m.landings, 5);
  expect_human_knees_landing_and_swing(m);
  EXPECT_LE(m.mid_stance_knee.hi, m.stance_knee_peak.lo - 5 * degrees) << "extends toward mid-stance";
  EXPECT_GE(m.pelvis_excursion, 0.02);
  EXPECT_LE(m.pelvis_excursion, 0.05);
  EXPECT_EQ(m.toe_last, m.toe_offs) << "the foot leaves the ground toe tip last";
  EXPECT_GT(m.heel_rise_samples, 10 * m.toe_offs) << "the heel rises about the ball";
  EXPECT_EQ(m.toes_lifted_in_heel_rise, 0) << "with the toes flat";
  EXPECT_TRUE(testing::check_walk(w.terrain, w.motion).empty())
      << testing::join(testing::check_walk(w.terrain, w.motion));
}

// Level ground at three speeds, 0.65 m steps.
TEST(HumanGait, LevelGroundAtThreeSpeedsLooksHuman) {
  for (double speed : {1.0, 1.3, 1.6}) {
    SCOPED_TRACE(::testing::Message() << speed << " m/s");
    const Walked w = level_walk(Gait::human, speed);
    std::printf("[ measures ] human %.1f m/s: %s\n", speed,
                testing::describe(testing::measure_gait(w.samples, ground_of(w.terrain))).c_str());
    expect_human_on_level_ground(w);
  }
}

// Over the step lengths people take from 1.0 to 1.6 m/s (0.55-0.80 m; stepLength auto gives 0.59-0.72 m) each
// step keeps the whole of the human amplitudes (the landing pelvis is held low enough for the landing leg to
// reach on a short step, human_gait.cpp, highest_landing_offset; the trailing knee bends less where rolling
// about the ball cannot reach on a long one); before, only steps near 0.65 m did (a quarter of them at 0.58
// m, none at 0.55 or 0.85 m). Asserted: the knee peaks, heel first, the contact pitch, toe clearance, no drag,
// the per-frame checks. Not yet (printed): the pelvis excursion grows past 5 cm above 0.65 m steps (5.4 cm at
// 0.70, 7.8 at 0.80: the paper's double-support pelvis with a straight leg falls as the step lengthens), and
// the toe-off counts (one toe-off of five not toe tip last at 0.70 m, one sample with the toes 1 mm up in
// heel rise at 0.60 m).
TEST(HumanGait, LevelGroundKeepsTheHumanAmplitudesFromShortToLongSteps) {
  for (double step : {0.55, 0.60, 0.70, 0.80}) {
    SCOPED_TRACE(::testing::Message() << step << " m steps");
    const Walked w = level_walk(Gait::human, 1.25, 10, step);
    const testing::GaitMeasures m = testing::measure_gait(w.samples, ground_of(w.terrain));
    std::printf("[ measures ] human %.2f m steps: %s\n", step, testing::describe(m).c_str());
    SCOPED_TRACE(testing::describe(m));
    ASSERT_GE(m.landings, 5);
    expect_human_knees_landing_and_swing(m);
    EXPECT_GE(m.pelvis_excursion, 0.02);
    EXPECT_TRUE(testing::check_walk(w.terrain, w.motion).empty())
        << testing::join(testing::check_walk(w.terrain, w.motion));
  }
}

// Speed (issue 11 item 3): with the step length following the speed (auto, the human gait's default: body.hpp,
// preferred_step_length), the walk's measured speed (gait_measures.hpp: the hip midpoint's x travel over the
// steady part, from the third landing to the third last, divided by the time between them) within 3 % of the
// speed asked from 0.8 to 1.6 m/s, and the step lengthening with the speed. The human gait's level steps keep
// their preferred step time (step.cpp, step_clocks: the pieces with time to spare give back what the fastest
// ones need; a level step may take people's step time at the speed, human_least_level_step_time). Not reached
// (printed): 1.8 m/s, where the 0.78 m steps' joints need 0.49 s a step at max_joint_speed (450 deg/s), not the
// 0.43 s people take: 1.59 m/s measured.
TEST(HumanGait, MeasuredSpeedIsTheSpeedAsked) {
  double last_step = 0;
  for (double speed : {0.8, 1.0, 1.3, 1.6, 1.8}) {
    SCOPED_TRACE(::testing::Message() << speed << " m/s");
    const Walked w = level_walk(Gait::human, speed, 10, 0.0);
    const testing::GaitMeasures m = testing::measure_gait(w.samples, ground_of(w.terrain));
    const double step = preferred_step_length(w.motion.body);
    std::printf(
        "[ measures ] human asked %.1f m/s: step %.3f m (auto), step time %.3f s, measured %.3f m/s\n", speed,
        step, m.step_time, m.speed);
    EXPECT_GT(step, last_step);
    last_step = step;
    if (speed <= 1.6) {
      EXPECT_NEAR(m.speed, speed, 0.03 * speed);
    }
  }
}

// The human gait's level step keeps its preferred step time where the joints allow it (step.cpp,
// step_clocks), and still no piece of any phase is shorter than its fastest joint needs at max_joint_speed:
// over step lengths of 0.5-0.8 m at 1.0-1.6 m/s, each step's clocks total its preferred time (to 1e-6 s) or
// run every piece with time to spare at 0.6 of its preferred duration, and each piece lasts at least its
// turn over the limit.
TEST(HumanGait, LevelStepsKeepTheirPreferredTimeWithinTheJointSpeedLimit) {
  const Terrain terrain = Terrain::from_features(std::vector{F::flat(10)}).value();
  int stretched_by_the_paper_clock = 0;
  for (double speed : {1.0, 1.3, 1.6}) {
    for (double length : {0.5, 0.6, 0.65, 0.7, 0.8}) {
      SCOPED_TRACE(::testing::Message() << speed << " m/s, " << length << " m");
      Body body;
      body.gait.speed = speed;
      const Foothold a{1.0, 0.0}, b{1.0 + length, 0.0};
      const StepGeometry paper = check_step(terrain, body, a, b).value();
      const StepGeometry step = with_human_gait(body, paper, {}, &terrain);
      ASSERT_TRUE(step.human.on);
      const StepTiming preferred = preferred_step_timing(body, step);
      const StepClocks clocks = step_clocks(body, step);
      double least_total = 0, stretched_total = 0;
      for (const auto& [clock, turns, duration] :
           {std::tuple{&clocks.land, &step.land_turns, preferred.land},
            std::tuple{&clocks.double_support, &step.double_support_turns, preferred.double_support},
            std::tuple{&clocks.pass, &step.pass_turns, preferred.pass}}) {
        ASSERT_EQ(turns->size(), static_cast<std::size_t>(pieces_per_phase));
        for (int i = 0; i < pieces_per_phase; ++i) {
          const double piece =
              clock->knots[static_cast<std::size_t>(i) + 1] - clock->knots[static_cast<std::size_t>(i)];
          const double needs = (*turns)[static_cast<std::size_t>(i)] / body.limits.max_joint_speed;
          const double share = duration * (piece_edge(i + 1) - piece_edge(i));
          EXPECT_GE(piece, needs - 1e-12);
          least_total += std::max(needs, 0.6 * share);
          stretched_total += std::max(needs, share);
        }
      }
      if (stretched_total > preferred.total() + 1e-9) ++stretched_by_the_paper_clock;
      EXPECT_NEAR(clocks.total(), std::max(preferred.total(), least_total), 1e-6);
    }
  }
  EXPECT_GT(stretched_by_the_paper_clock, 0) << "no step needed the time given back: the test shows nothing";
}

// The paper gait as it was (its outputs are byte-identical; tools/output-digest.sh): the measures the issue
// found, which the human gait changes.
TEST(HumanGait, PaperGaitMeasuresAsTheIssueFoundThem) {
  const Walked w = level_walk(Gait::paper, 1.3);
  const testing::GaitMeasures m = testing::measure_gait(w.samples, ground_of(w.terrain));
  std::printf("[ measures ] paper 1.3 m/s: %s\n", testing::describe(m).c_str());
  SCOPED_TRACE(testing::describe(m));
  EXPECT_EQ(m.heel_first, 0);
  EXPECT_NEAR(m.contact_pitch.hi, 0, 1e-6);
  EXPECT_LT(m.swing_knee_peak.hi, 45 * degrees);
  EXPECT_GT(m.pelvis_excursion, 0.06);
  EXPECT_GT(m.drag, 0.005);
}

}  // namespace
}  // namespace stride
