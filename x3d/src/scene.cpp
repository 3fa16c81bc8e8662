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

// Lines every metre across and along the walk, from z0 to z1 and x = -half_width to half_width, at height y.
Shape ground_grid(double z0, double z1, double half_width, double y) {
  Shape grid;
  grid.kind = Shape::Kind::lines;
  grid.colour = {0.33, 0.44, 0.28};
  auto line = [&](glm::dvec3 a, glm::dvec3 b) {
    const int at = static_cast<int>(grid.points.size());
    grid.points.push_back(a);
    grid.points.push_back(b);
    grid.index.insert(grid.index.end(), {at, at + 1, -1});
  };
  for (double z = z0; z <= z1 + 1e-9; z += 1) line({-half_width, y, z}, {half_width, y, z});
  for (double x = -half_width; x <= half_width + 1e-9; x += 1) line({x, y, z0}, {x, y, z1});
  return grid;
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
  // The ground: a plane reaching 500 m every way (to the horizon at walking scale; the Background's ground
  // colour takes over beyond it), and on it a grid of 1 m squares, a shade darker, to give scale.
  const double reach = 500, centre_z = 0.5 * (terrain.start_x() + terrain.end_x());
  shapes.push_back(box_between({-reach, base - 0.05, centre_z - reach},
                               {reach, base - 0.002, centre_z + reach}, ground_colour));
  shapes.push_back(
      ground_grid(std::floor(terrain.start_x()) - 20, std::ceil(terrain.end_x()) + 20, 15,
                  base + 0.005));  // above the plane (no depth fighting), hidden under the terrain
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

// The walk's extent: pelvis x and height ranges (engine frame, m).
struct Extent {
  double first_x = 0, last_x = 0, bottom = 0, top = 0;
};
Extent extent_of(const Motion& motion) {
  Extent e{motion.frames.front().pelvis.x, motion.frames.front().pelvis.x, motion.frames.front().pelvis.y,
           motion.frames.front().pelvis.y};
  for (const Frame& f : motion.frames) {
    e.first_x = std::min(e.first_x, f.pelvis.x);
    e.last_x = std::max(e.last_x, f.pelvis.x);
    e.top = std::max(e.top, f.pelvis.y);
    e.bottom = std::min(e.bottom, f.pelvis.y);
  }
  return e;
}

constexpr double field_of_view = 0.785398;  // rad, the frame's smaller side (its height)
// How far the following camera stands beside the walker: the figure's height is half the frame's.
double follow_distance(double stature) { return 2 * stature / (2 * std::tan(field_of_view / 2)); }

// The pelvis path (engine x, height) low-passed: a centred moving average over `window` seconds, run twice
// (a triangle of twice the width, which leaves nothing of the step's rise and fall), its half-width shrunk
// near the ends so the path still starts and ends where the walker stands.
std::vector<glm::dvec2> smoothed_pelvis(const Motion& motion, double window) {
  std::vector<glm::dvec2> path;
  for (const Frame& f : motion.frames) path.push_back(f.pelvis);
  const auto half = static_cast<std::ptrdiff_t>(std::lround(0.5 * window * motion.fps));
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<glm::dvec2> sum(path.size() + 1, glm::dvec2{0});
    for (std::size_t i = 0; i < path.size(); ++i) sum[i + 1] = sum[i] + path[i];
    const auto n = static_cast<std::ptrdiff_t>(path.size());
    std::vector<glm::dvec2> out(path.size());
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const std::ptrdiff_t h = std::min({half, i, n - 1 - i});
      out[static_cast<std::size_t>(i)] =
          (sum[static_cast<std::size_t>(i + h + 1)] - sum[static_cast<std::size_t>(i - h)]) /
          static_cast<double>(2 * h + 1);
    }
    path = std::move(out);
  }
  return path;
}

// The following camera's track: beside the walker on its right (-X), level with the middle of the figure,
// four keys a second of the smoothed path.
void follow_tracks(const Motion& motion, double hip_height, Scene& scene) {
  const double stature = hip_height / 0.53, distance = follow_distance(stature);
  const std::vector<glm::dvec2> path = smoothed_pelvis(motion, 1.2);
  const std::size_t every = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(motion.fps / 4)));
  std::vector<std::size_t> picks;
  for (std::size_t i = 0; i < path.size(); i += every) picks.push_back(i);
  if (picks.back() + 1 != path.size()) picks.push_back(path.size() - 1);
  for (std::size_t i : picks) {
    const double key = std::clamp(motion.frames[i].time / motion.duration, 0.0, 1.0);
    if (!scene.follow_position.key.empty() && key <= scene.follow_position.key.back()) continue;
    const glm::dvec3 centre{0, path[i].y - hip_height + 0.5 * stature, path[i].x};
    scene.follow_centre.key.push_back(key);
    scene.follow_centre.value.push_back(centre);
    scene.follow_position.key.push_back(key);
    scene.follow_position.value.push_back(centre - glm::dvec3{distance, 0, 0});
  }
  for (PositionTrack* t : {&scene.follow_position, &scene.follow_centre}) {
    if (t->key.front() > 0) {
      t->key.insert(t->key.begin(), 0.0);
      t->value.insert(t->value.begin(), t->value.front());
    }
    if (t->key.back() < 1) {
      t->key.push_back(1.0);
      t->value.push_back(t->value.back());
    }
  }
}

// "follow" (first): beside the walker, moved by follow_tracks; "three_quarter": from ahead, to the walker's
// left and above, the whole course in view as the walker comes toward it; "side": from the walker's right
// far enough back to hold the whole walk, like the paper's figures. Each turns about the point it looks at.
std::vector<ViewpointModel> viewpoints(const Motion& motion, double hip_height, const Scene& scene) {
  const Extent e = extent_of(motion);
  const double stature = hip_height / 0.53;
  const glm::dvec3 centre{0, 0.5 * (e.bottom - hip_height + e.top - hip_height + stature),
                          0.5 * (e.first_x + e.last_x)};
  const double length = e.last_x - e.first_x, height = e.top - e.bottom + stature;
  const double half_extent = std::max(0.5 * length + 1.0, 0.5 * height + 0.5) * 1.05;
  const double distance = std::max(3.0, half_extent / std::tan(field_of_view / 2));
  std::vector<ViewpointModel> views;
  if (!scene.follow_centre.key.empty()) {
    const glm::dvec3 at = scene.follow_centre.value.front();
    views.push_back(look_at("follow", "Following the walker", scene.follow_position.value.front(), at));
  }
  // From ahead: the course seen at about 40 degrees off its line, from 25 degrees up; far enough that its
  // length (foreshortened) and its height fit.
  const glm::dvec3 from_ahead = glm::normalize(glm::dvec3{0.60, 0.45, 0.75});
  const double across = std::sqrt(1 - from_ahead.z * from_ahead.z);
  const double fit = std::max(0.5 * length * across / 1.4 + 0.8, 0.5 * height + 0.8) * 1.1;
  const double ahead = std::max(4.0, fit / std::tan(field_of_view / 2) + 0.5 * length * from_ahead.z);
  views.push_back(
      look_at("three_quarter", "Three-quarter view from ahead", centre + from_ahead * ahead, centre));
  views.push_back(look_at("side", "Side view of the whole walk", {-distance, centre.y, centre.z}, centre));
  for (ViewpointModel& v : views) v.field_of_view = field_of_view;
  return views;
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
  if (static_cast<std::size_t>(options.figure) >= std::size(figure_names)) {
    return invalid("figure must be auto, skin, segments or skeleton", "figure");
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
  const auto has_control = [](const std::string& text) {
    return std::any_of(text.begin(), text.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; });
  };
  if (has_control(options.title)) return invalid("title has a control character", "title");
  if (has_control(options.file_name) || options.file_name.find('/') != std::string::npos)
    return invalid("file name has a '/' or a control character", "file_name");
  if (!options.url.empty()) {
    const bool web = options.url.rfind("http://", 0) == 0 || options.url.rfind("https://", 0) == 0;
    if (!web || has_control(options.url) || options.url.find_first_of(" \"'<>") != std::string::npos)
      return invalid("url must start with http:// or https:// and have no space, quote, '<' or '>'", "url");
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
  scene.file_name = options.file_name;
  scene.identifier = options.url;
  if (!options.url.empty() && options.url.back() == '/') scene.identifier += options.file_name;
  scene.x3d_version = options.x3d_version;
  scene.loop = options.loop;
  const NameSet names = options.x3d_version == X3dVersion::v4_0 ? NameSet::hanim_v2 : NameSet::iso19774_v1;
  scene.humanoid =
      build_humanoid(motion.body, names, options.figure == Figure::automatic ? Figure::skin : options.figure);
  Timelines full = sample_timelines(scene.humanoid, motion.body, motion);
  scene.timelines =
      options.reduce_keys ? reduce_keys(full, scene.humanoid, reduction_bounds(options)) : std::move(full);
  scene.terrain = terrain_shapes(terrain, options.terrain_width_m);
  if (options.markers) scene.markers = footstep_markers(motion);
  if (options.pelvis_path) scene.pelvis_path = pelvis_path(motion);
  follow_tracks(motion, scene.humanoid.hip_height, scene);
  scene.viewpoints = viewpoints(motion, scene.humanoid.hip_height, scene);
  return scene;
}

}  // namespace stride::x3d
