// The figure (stride/x3d/figure.hpp) as geometry: the skin is closed surfaces wound outward with a human's
// volume and stature for its hip height, standing on its soles and reaching the heel and toe-tip sites; its
// weights are sound; it follows the Body's dimensions; the rigid segments are closed surfaces too, each in
// the segment of the joint that moves it.
#include "stride/x3d/figure.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <map>
#include <utility>
#include <vector>

#include "stride/x3d/humanoid.hpp"

namespace stride::x3d {
namespace {

// Volume enclosed by triangles (divergence theorem): positive when they face outward, m^3.
double signed_volume(const std::vector<glm::dvec3>& points, const std::vector<std::int32_t>& triangles) {
  double v = 0;
  for (std::size_t i = 0; i + 2 < triangles.size(); i += 3) {
    const glm::dvec3 a = points[static_cast<std::size_t>(triangles[i])];
    const glm::dvec3 b = points[static_cast<std::size_t>(triangles[i + 1])];
    const glm::dvec3 c = points[static_cast<std::size_t>(triangles[i + 2])];
    v += glm::dot(a, glm::cross(b, c)) / 6;
  }
  return v;
}

// Closed and consistently wound: every directed edge once, and its reverse once.
bool closed_and_oriented(const std::vector<std::int32_t>& triangles) {
  std::map<std::pair<std::int32_t, std::int32_t>, int> edges;
  for (std::size_t i = 0; i + 2 < triangles.size(); i += 3) {
    for (int e = 0; e < 3; ++e) ++edges[{triangles[i + e], triangles[i + (e + 1) % 3]}];
  }
  return std::all_of(edges.begin(), edges.end(), [&](const auto& edge) {
    const auto reverse = edges.find({edge.first.second, edge.first.first});
    return edge.second == 1 && reverse != edges.end() && reverse->second == 1;
  });
}

Body tall_body() {
  Body b;
  b.geometry.thigh *= 1.12;
  b.geometry.shank *= 1.12;
  b.geometry.hip_width = 0.2;
  return b;
}

TEST(Figure, TheSkinIsAClosedOutwardBodyOfHumanVolumeAndStature) {
  for (const Body& body : {Body{}, tall_body()}) {
    const HumanoidModel h = build_humanoid(body, NameSet::iso19774_v1, Figure::skin);
    const SkinMesh& m = h.skin;
    ASSERT_FALSE(m.empty());
    ASSERT_EQ(m.normals.size(), m.points.size());
    ASSERT_EQ(m.colours.size(), m.points.size());
    ASSERT_EQ(m.influences.size(), m.points.size());
    for (std::int32_t i : m.triangles) ASSERT_TRUE(i >= 0 && static_cast<std::size_t>(i) < m.points.size());
    EXPECT_TRUE(closed_and_oriented(m.triangles));
    // Scaled to the default figure's hips, the volume of an adult of 55-100 kg (about 1 kg per litre).
    const double scale = std::pow(0.912 / h.hip_height, 3), volume = signed_volume(m.points, m.triangles);
    EXPECT_GT(volume * scale, 0.055);
    EXPECT_LT(volume * scale, 0.100);
    // Normals outward and of unit length: pushing each point 1 mm along its normal grows the body.
    std::vector<glm::dvec3> pushed = m.points;
    for (std::size_t i = 0; i < pushed.size(); ++i) {
      EXPECT_NEAR(glm::length(m.normals[i]), 1.0, 1e-9);
      pushed[i] += 0.001 * m.normals[i];
    }
    EXPECT_GT(signed_volume(pushed, m.triangles), volume);
    // Stature about 1.9 hip heights (people: 1.8-2.0); the soles on y = 0.
    double top = 0, bottom = 1;
    for (const glm::dvec3& p : m.points) {
      top = std::max(top, p.y);
      bottom = std::min(bottom, p.y);
    }
    EXPECT_GT(top / h.hip_height, 1.8);
    EXPECT_LT(top / h.hip_height, 2.0);
    EXPECT_NEAR(bottom, 0, 1e-9);
    std::printf("skin: %zu points, %zu triangles, %.1f litres, %.2f m tall\n", m.points.size(),
                m.triangles.size() / 3, volume * 1000, top);
  }
}

TEST(Figure, TheFeetReachTheHeelAndToeTipSites) {
  const Body body;
  const HumanoidModel h = build_humanoid(body, NameSet::hanim_v2, Figure::skin);
  for (Side side : {Side::left, Side::right}) {
    const JointModel& ankle = h.joint(side == Side::left ? JointId::l_ankle : JointId::r_ankle);
    double back = 0, front = 0;
    for (const glm::dvec3& p : h.skin.points) {
      if (std::abs(p.x - ankle.center.x) > 0.06 || p.y > body.geometry.ankle_height) continue;
      back = std::min(back, p.z);
      front = std::max(front, p.z);
    }
    EXPECT_NEAR(back, ankle.segment.sites.at(0).position.z, 0.003);
    EXPECT_NEAR(front, h.toe_tip[side == Side::left ? 0 : 1].z, 0.003);
  }
}

TEST(Figure, EachSkinPointMovesWithOneOrTwoMovingJointsWhoseWeightsSumToOne) {
  const HumanoidModel h = build_humanoid(Body{}, NameSet::hanim_v2, Figure::skin);
  std::vector<std::size_t> per_joint(h.joints.size(), 0);
  for (const auto& influences : h.skin.influences) {
    ASSERT_GE(influences.size(), 1u);
    ASSERT_LE(influences.size(), 2u);
    double sum = 0;
    for (const SkinInfluence& in : influences) {
      ASSERT_LT(in.joint, h.joints.size());
      EXPECT_TRUE(h.joints[in.joint].id.has_value()) << h.joints[in.joint].name << " never turns";
      EXPECT_GT(in.weight, 0);
      sum += in.weight;
      ++per_joint[in.joint];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
  // Every moving joint but the root (whose turn nothing uses) carries part of the skin.
  for (std::size_t j = 0; j < h.joints.size(); ++j) {
    if (h.joints[j].id && *h.joints[j].id != JointId::humanoid_root) {
      EXPECT_GT(per_joint[j], 0u) << h.joints[j].name;
    }
  }
}

TEST(Figure, TheSkinFollowsTheBodysDimensions) {
  const Body body;
  Body longer = body;
  longer.geometry.shank += 0.05;
  const HumanoidModel a = build_humanoid(body, NameSet::iso19774_v1, Figure::skin);
  const HumanoidModel b = build_humanoid(longer, NameSet::iso19774_v1, Figure::skin);
  // The knee's points rise with the longer shank.
  const double knee_a = a.joint(JointId::l_knee).center.y, knee_b = b.joint(JointId::l_knee).center.y;
  EXPECT_NEAR(knee_b - knee_a, 0.05, 1e-12);
  // So does the crown (the trunk and head scale with the hip height).
  const auto highest = [](const SkinMesh& m) {
    double y = 0;
    for (const glm::dvec3& p : m.points) y = std::max(y, p.y);
    return y;
  };
  EXPECT_GT(highest(b.skin), highest(a.skin) + 0.05);
}

TEST(Figure, RigidSegmentsAreClosedAndSitInTheirJointsSegments) {
  for (Figure figure : {Figure::segments, Figure::skeleton}) {
    SCOPED_TRACE(to_string(figure));
    const HumanoidModel h = build_humanoid(Body{}, NameSet::iso19774_v1, figure);
    EXPECT_TRUE(h.skin.empty());
    std::size_t with_shapes = 0;
    for (const JointModel& j : h.joints) {
      if (j.segment.shapes.empty()) continue;
      ++with_shapes;
      EXPECT_TRUE(j.id.has_value()) << j.name;
      for (const Shape& s : j.segment.shapes) {
        if (s.kind != Shape::Kind::faces) continue;
        std::vector<std::int32_t> triangles;
        for (int i : s.index) {
          if (i >= 0) triangles.push_back(i);
        }
        EXPECT_TRUE(closed_and_oriented(triangles)) << j.name;
        EXPECT_GT(signed_volume(s.points, triangles), 0) << j.name;
        EXPECT_EQ(s.normals.size(), s.points.size()) << j.name;
      }
    }
    // Pelvis, trunk, head; thighs, shins, feet, toes; upper arms, forearms, hands (the skeleton: a ball at
    // each of the same moving joints).
    EXPECT_EQ(with_shapes, 17u);
  }
}

}  // namespace
}  // namespace stride::x3d
