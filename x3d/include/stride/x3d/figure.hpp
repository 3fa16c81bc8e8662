#pragma once
// The humanoid's visible figure, generated from the Body's dimensions (through the joint centres of
// build_humanoid), in the humanoid's coordinates in the default pose (the bind pose: legs straight, feet flat,
// arms hanging; scene frame, Y up, facing +Z, m). Three kinds:
//
//   skin       one closed-surface mesh for the HAnimHumanoid's skin: each point moves with one joint, or with
//              two blended across a joint (weights summing to 1), so the surface stays whole and smooth as
//              the joints turn. Browsers move a point p by sum_j w_j M_j p, M_j the joint's transformation
//              from the bind pose (Castle Game Engine and X_ITE both read skinCoord as the bind pose when no
//              binding coordinates are given, and both need every joint listed in the humanoid's joints).
//   segments   the same body cut at the joints into rigid pieces, one per segment, each closed at a joint by
//              a dome centred on the joint centre, so a turn about the joint opens no gap (for the formats
//              whose browsers cannot skin: VRML97's H-Anim PROTOs, X3DOM's core).
//   skeleton   thin bones between the moving joints and a ball at each (a diagnostic view).
//
// The body is described as five kinds of limb (torso with head, legs, feet, arms with hands): a limb is a
// straight axis with cross-sections (rounded ellipses) along it and the joints that move it; the mesh is the
// surface through the sections, closed at each end by a dome. Shapes and proportions are those of an adult,
// scaled by the hip height over the H-Anim default figure's 0.912 m; lengths the Body gives (thigh, shank,
// ankle height, heel and toe lengths, hip width) are used as given.

#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>
#include <string_view>
#include <vector>

#include "stride/body.hpp"
#include "stride/x3d/shape.hpp"

namespace stride::x3d {

struct HumanoidModel;
enum class JointId;

enum class Figure {
  automatic,  // the best the format shows: skin in X3D and the X_ITE page, segments in VRML97 and X3DOM
  skin,
  segments,
  skeleton,
};
inline constexpr const char* figure_names[] = {"auto", "skin", "segments", "skeleton"};  // in enum order
const char* to_string(Figure figure);

// One joint's share in moving a skin point.
struct SkinInfluence {
  std::size_t joint = 0;  // index into HumanoidModel::joints
  double weight = 0;      // (0, 1]; a point's weights sum to 1
};

// The skin: points and normals (one per point, outward, unit), a colour per point (clothes and skin), and
// triangles (three point indices each, counter-clockwise seen from outside).
struct SkinMesh {
  std::vector<glm::dvec3> points;   // humanoid coordinates, bind pose, m
  std::vector<glm::dvec3> normals;  // one per point
  std::vector<glm::dvec3> colours;  // one per point, 0..1
  std::vector<std::int32_t> triangles;
  std::vector<std::vector<SkinInfluence>> influences;  // one list per point
  bool empty() const { return points.empty(); }
};

// The skin of a humanoid built for `body` (its joints' centres and ids). Pure: the same inputs give the
// same mesh.
SkinMesh skin_mesh(const Body& body, const HumanoidModel& humanoid);

// The rigid figures: shapes for each segment, as (moving joint whose segment holds it, shape), humanoid
// coordinates.
struct SegmentShape {
  JointId joint;
  Shape shape;
};
std::vector<SegmentShape> segment_shapes(const Body& body, const HumanoidModel& humanoid);
std::vector<SegmentShape> skeleton_shapes(const HumanoidModel& humanoid);

}  // namespace stride::x3d
