#include "stride/x3d/scene.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "stride/skeleton.hpp"

namespace stride::x3d {

namespace {

const glm::dvec3 stone_a{0.63, 0.61, 0.57};
const glm::dvec3 stone_b{0.50, 0.49, 0.46};
const glm::dvec3 ground_colour{0.42, 0.55, 0.35};

Error invalid(std::string message, std::string field = {}) {
  return Error::invalid_argument(std::move(field), std::move(message));
}

bool in_range(double value, double low_exclusive, double high_inclusive) {
  return std::isfinite(value) && value > low_exclusive && value <= high_inclusive;
}

// A prism from x = -w to w under the sloped top from (z0, y0) to (z1, y1), down to `base`.
Shape slope_prism(double w, double z0, double y0, double z1, double y1, double base, glm::dvec3 colour) {
  Shape s;
  s.kind = Shape::Kind::faces;
  s.colour = colour;
  // 0..3 at x = -w, 4..7 at x = +w: bottom-start, bottom-end, top-end, top-start.
  for (double x : {-w, w}) {
    s.points.push_back({x, base, z0});
    s.points.push_back({x, base, z1});
    s.points.push_back({x, y1, z1});
    s.points.push_back({x, y0, z0});
  }
  s.index = {0, 3, 2, 1, -1,   // -X side (seen from -X)
             4, 5, 6, 7, -1,   // +X side
             3, 7, 6, 2, -1,   // sloped top
             0, 1, 5, 4, -1,   // bottom
             0, 4, 7, 3, -1,   // start face (-Z)
             1, 2, 6, 5, -1};  // end face (+Z)
  return s;
}

Status check_inputs(const Motion& motion, const SceneOptions& options) {
  if (auto status = validate(options); !status) return status.error();
  if (auto status = motion.body.validate(); !status) return status.error();
  if (motion.frames.empty()) return invalid("the motion has no frames", "motion");
  if (!(motion.duration > 0) || !std::isfinite(motion.duration)) {
    return invalid("the motion's duration must be positive", "motion.duration");
  }
  for (const Frame& f : motion.frames) {
    if (!std::isfinite(f.time) || !std::isfinite(f.pelvis.x) || !std::isfinite(f.pelvis.y)) {
      return invalid("the motion has a frame that is not finite", "motion.frames");
    }
  }
  return Ok{};
}

// The terrain pieces (a box per solid level segment, a prism per sloped one, alternating greys), then the
// ground slab under them.
std::vector<Shape> terrain_shapes(const Terrain& terrain, double terrain_width) {
  double lowest = 0;
  bool first = true;
  for (const TerrainSegment& s : terrain.segments()) {
    const double lo = std::min(s.z0, s.z1);
    lowest = first ? lo : std::min(lowest, lo);
    first = false;
  }
  const double base = lowest - 0.1;
  const double half_width = terrain_width / 2;  // scene x
  std::vector<Shape> shapes;
  std::size_t piece = 0;
  for (const TerrainSegment& s : terrain.segments()) {
    if (!s.solid || s.x1 <= s.x0) continue;
    const glm::dvec3 colour = piece++ % 2 == 0 ? stone_a : stone_b;
    if (s.level()) {
      shapes.push_back(
          box_between({-half_width, base, s.x0}, {half_width, std::max(s.z0, base + 0.001), s.x1}, colour));
    } else {
      shapes.push_back(slope_prism(half_width, s.x0, s.z0, s.x1, s.z1, base, colour));
    }
  }
  const double margin = 6.0;
  const double ground_half_width = std::max(margin + 4, half_width + 4);  // scene x
  shapes.push_back(box_between({-ground_half_width, base - 0.05, terrain.start_x() - margin},
                               {ground_half_width, base - 0.002, terrain.end_x() + margin}, ground_colour));
  return shapes;
}

// A thin slab under each sole where the foot is set down, blue for the left foot and orange for the right.
// Each marker sits across the walk where the foot's ankle is when it is set down (the human gait sets the
// feet inside the hips' lines).
std::vector<Shape> footstep_markers(const Motion& motion) {
  const Body& body = motion.body;
  std::vector<Shape> markers;
  for (const Footstep& step : motion.footsteps) {
    auto frame = std::lower_bound(motion.frames.begin(), motion.frames.end(), step.time,
                                  [](const Frame& f, double t) { return f.time < t; });
    if (frame == motion.frames.end()) frame = motion.frames.end() - 1;
    const double x = skeleton_points(body, skeleton_pose(body, *frame)).leg(step.foot).ankle.y;
    const glm::dvec3 colour =
        step.foot == Foot::left ? glm::dvec3{0.15, 0.35, 0.95} : glm::dvec3{0.95, 0.3, 0.1};
    Shape m = box_between(
        {x - 0.06, step.hold.height + 0.001, step.hold.x - body.geometry.heel_length - 0.01},
        {x + 0.06, step.hold.height + 0.005, step.hold.x + body.geometry.toe_length + 0.01}, colour);
    m.transparency = 0.3;
    markers.push_back(m);
  }
  return markers;
}

Shape pelvis_path(const Motion& motion) {
  Shape path;
  path.kind = Shape::Kind::lines;
  path.colour = {0.9, 0.1, 0.6};
  for (const Frame& f : motion.frames) path.points.push_back(to_scene(skeleton_pose(motion.body, f).pelvis));
  return path;
}

// "side" from the walker's right far enough back to hold the whole walk; "three_quarter" from ahead-left and
// above at its middle.
std::vector<ViewpointModel> viewpoints(const Motion& motion, double hip_height) {
  double first_x = motion.frames.front().pelvis.x, last_x = first_x, top = motion.frames.front().pelvis.y;
  double bottom = top;
  for (const Frame& f : motion.frames) {
    first_x = std::min(first_x, f.pelvis.x);
    last_x = std::max(last_x, f.pelvis.x);
    top = std::max(top, f.pelvis.y);
    bottom = std::min(bottom, f.pelvis.y);
  }
  const double stature = hip_height / 0.53;
  const glm::dvec3 centre{0, 0.5 * (bottom - hip_height + top - hip_height + stature),
                          0.5 * (first_x + last_x)};
  const double fov = 0.785398;
  const double half_extent =
      std::max(0.5 * (last_x - first_x) + 1.0, 0.5 * (top - bottom + stature) + 0.5) * 1.05;
  const double distance = std::max(3.0, half_extent / std::tan(fov / 2));
  const double near = std::min(distance, 2.2 * stature + 0.5 * (last_x - first_x));
  return {look_at("side", "Side view", {-distance, centre.y, centre.z}, centre),
          look_at("three_quarter", "Three-quarter view",
                  centre + glm::dvec3{0.55 * near, 0.45 * near, 0.65 * near}, centre)};
}

}  // namespace

const char* to_string(X3dVersion version) { return version == X3dVersion::v4_0 ? "4.0" : "3.3"; }

std::optional<X3dVersion> x3d_version_from_string(std::string_view text) {
  if (text == "3.3") return X3dVersion::v3_3;
  if (text == "4.0") return X3dVersion::v4_0;
  return std::nullopt;
}

ReductionBounds reduction_bounds(const SceneOptions& options) {
  ReductionBounds bounds;
  bounds.joint_rad = options.joint_tolerance_deg * degrees;
  bounds.foot_m = options.foot_tolerance_m;
  return bounds;
}

stride::Status validate(const SceneOptions& options) {
  if (options.x3d_version != X3dVersion::v3_3 && options.x3d_version != X3dVersion::v4_0) {
    return invalid("X3D version must be 3.3 or 4.0", "x3d_version");
  }
  if (!in_range(options.joint_tolerance_deg, 0, 10)) {
    return invalid("joint tolerance must be in (0, 10] degrees", "joint_tolerance_deg");
  }
  if (!in_range(options.foot_tolerance_m, 0, 0.1)) {
    return invalid("foot tolerance must be in (0, 0.1] m", "foot_tolerance_m");
  }
  if (!in_range(options.terrain_width_m, 0, 100)) {
    return invalid("terrain width must be in (0, 100] m", "terrain_width_m");
  }
  for (char c : options.title) {
    if (static_cast<unsigned char>(c) < 0x20) return invalid("title has a control character", "title");
  }
  return Ok{};
}

ViewpointModel look_at(std::string name, std::string description, glm::dvec3 position, glm::dvec3 target) {
  ViewpointModel v;
  v.name = std::move(name);
  v.description = std::move(description);
  v.position = position;
  v.center_of_rotation = target;
  const glm::dvec3 dir = glm::normalize(target - position);
  const double yaw = std::atan2(-dir.x, -dir.z);
  const double pitch = std::asin(std::clamp(dir.y, -1.0, 1.0));
  const glm::dquat q = glm::angleAxis(yaw, glm::dvec3{0, 1, 0}) * glm::angleAxis(pitch, glm::dvec3{1, 0, 0});
  const double angle = 2 * std::acos(std::clamp(q.w, -1.0, 1.0));
  const double s = std::sqrt(std::max(0.0, 1 - q.w * q.w));
  v.angle = angle;
  v.axis = s > 1e-9 ? glm::dvec3{q.x / s, q.y / s, q.z / s} : glm::dvec3{0, 1, 0};
  return v;
}

Result<Scene> build_scene(const Terrain& terrain, const Motion& motion, const SceneOptions& options) {
  if (auto status = check_inputs(motion, options); !status) return status.error();
  Scene scene;
  scene.title = options.title;
  scene.x3d_version = options.x3d_version;
  scene.loop = options.loop;
  const NameSet names = options.x3d_version == X3dVersion::v4_0 ? NameSet::hanim_v2 : NameSet::iso19774_v1;
  scene.humanoid = build_humanoid(motion.body, names);
  Timelines full = sample_timelines(scene.humanoid, motion.body, motion);
  scene.timelines =
      options.reduce_keys ? reduce_keys(full, scene.humanoid, reduction_bounds(options)) : std::move(full);
  scene.terrain = terrain_shapes(terrain, options.terrain_width_m);
  if (options.markers) scene.markers = footstep_markers(motion);
  if (options.pelvis_path) scene.pelvis_path = pelvis_path(motion);
  scene.viewpoints = viewpoints(motion, scene.humanoid.hip_height);
  return scene;
}

}  // namespace stride::x3d
