#include "stride/x3d/scene.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <numbers>
#include <optional>

#include "stride/plane_walk.hpp"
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

// Lines every metre both ways over a rectangle of the scene's ground (x0..x1, z0..z1), at height y.
Shape ground_grid_over(double x0, double x1, double z0, double z1, double y) {
  Shape grid;
  grid.kind = Shape::Kind::lines;
  grid.colour = {0.33, 0.44, 0.28};
  auto line = [&](glm::dvec3 a, glm::dvec3 b) {
    const int at = static_cast<int>(grid.points.size());
    grid.points.push_back(a);
    grid.points.push_back(b);
    grid.index.insert(grid.index.end(), {at, at + 1, -1});
  };
  for (double z = z0; z <= z1 + 1e-9; z += 1) line({x0, y, z}, {x1, y, z});
  for (double x = x0; x <= x1 + 1e-9; x += 1) line({x, y, z0}, {x, y, z1});
  return grid;
}

// Lines every metre across and along the walk, from z0 to z1 and x = -half_width to half_width, at height y.
Shape ground_grid(double z0, double z1, double half_width, double y) {
  return ground_grid_over(-half_width, half_width, z0, z1, y);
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

// ---- A walk along a path (plane_walk.hpp): the engine's plane is x, y on the ground, z up -----------------

glm::dvec2 heading_direction(double heading) { return {std::cos(heading), std::sin(heading)}; }
glm::dvec2 left_of(double heading) { return {-std::sin(heading), std::cos(heading)}; }
// A point of the ground plane at a height, in the scene.
glm::dvec3 scene_point(glm::dvec2 ground, double height) { return to_scene(glm::dvec3{ground, height}); }

// The path's pieces over arc lengths [from, to]: before its start and after its end the strip goes on
// straight along the end's heading, as PathTerrain's does.
std::vector<PathPiece> pieces_over(const GroundPath& path, double from, double to) {
  std::vector<PathPiece> pieces;
  const PathPoint first = path.at(0), last = path.at(path.length());
  if (from < 0)
    pieces.push_back(
        {from, -from, first.position + from * heading_direction(first.heading), first.heading, 0});
  for (const PathPiece& piece : path.pieces()) pieces.push_back(piece);
  if (to > path.length())
    pieces.push_back({path.length(), to - path.length(), last.position, last.heading, 0});
  return pieces;
}

// A prism over a strip of the ground: stations along it, each with its left and right edge points and the
// top's height there, down to `base`. Faces counter-clockwise seen from outside: top, bottom, both sides, both
// ends.
Shape strip_prism(const std::vector<glm::dvec2>& left, const std::vector<glm::dvec2>& right,
                  const std::vector<double>& top, double base, glm::dvec3 colour) {
  Shape s;
  s.kind = Shape::Kind::faces;
  s.colour = colour;
  // Station i: 4i left top, 4i+1 right top, 4i+2 right base, 4i+3 left base.
  for (std::size_t i = 0; i < left.size(); ++i) {
    s.points.push_back(scene_point(left[i], top[i]));
    s.points.push_back(scene_point(right[i], top[i]));
    s.points.push_back(scene_point(right[i], base));
    s.points.push_back(scene_point(left[i], base));
  }
  const auto face = [&](std::initializer_list<int> corners) {
    s.index.insert(s.index.end(), corners);
    s.index.push_back(-1);
  };
  for (int i = 0; i + 1 < static_cast<int>(left.size()); ++i) {
    const int a = 4 * i, b = 4 * (i + 1);
    face({a, a + 1, b + 1, b});          // top
    face({b + 3, b + 2, a + 2, a + 3});  // bottom
    face({a + 2, b + 2, b + 1, a + 1});  // right side
    face({b + 3, a + 3, a, b});          // left side
  }
  const int end = 4 * (static_cast<int>(left.size()) - 1);
  face({3, 2, 1, 0});                      // start
  face({end + 2, end + 3, end, end + 1});  // end
  return s;
}

// How many stations an arc of `turn` radians is drawn with: one every 6 degrees or so, at least its two ends.
std::size_t arc_stations(double turn) {
  return 2 + static_cast<std::size_t>(std::ceil(std::abs(turn) / (6 * degrees)));
}

// The part [a, b] (arc lengths) of one solid profile segment over one piece of the path, `half_width` to
// either side. On an arc the strip's inner edge stops at the arc's centre (a strip wider than the radius).
// PathTerrain keeps arcs level; a segment that is not level there would be drawn at its higher end.
Shape segment_over_piece(const TerrainSegment& segment, const PathPiece& piece, double a, double b,
                         double half_width, double base, glm::dvec3 colour) {
  const auto height = [&](double s) {
    if (segment.x1 <= segment.x0) return segment.z0;
    return segment.z0 + (segment.z1 - segment.z0) * (s - segment.x0) / (segment.x1 - segment.x0);
  };
  const bool arc = piece.curvature != 0;
  const std::size_t stations = arc ? arc_stations(piece.curvature * (b - a)) : 2;
  const double radius = arc ? 1 / std::abs(piece.curvature) : 0;
  const double reach_left = arc && piece.curvature > 0 ? std::min(half_width, radius) : half_width;
  const double reach_right = arc && piece.curvature < 0 ? std::min(half_width, radius) : half_width;
  std::vector<glm::dvec2> left, right;
  std::vector<double> top;
  for (std::size_t i = 0; i < stations; ++i) {
    const double s = a + (b - a) * static_cast<double>(i) / static_cast<double>(stations - 1);
    const PathPoint at = piece.at(s - piece.s0);
    left.push_back(at.position + reach_left * left_of(at.heading));
    right.push_back(at.position - reach_right * left_of(at.heading));
    const double h = arc ? std::max(segment.z0, segment.z1) : height(s);
    top.push_back(std::max(h, base + 0.001));
  }
  return strip_prism(left, right, top, base, colour);
}

// The terrain along a path: each solid segment of the profile over each piece of the path it spans (so a
// segment that runs round a corner is one colour, drawn in parts), alternating greys; then the ground, as on
// a straight walk, under the whole strip.
std::vector<Shape> path_terrain_shapes(const PathTerrain& laid) {
  const Terrain& terrain = laid.profile();
  double lowest = 0;
  bool first = true;
  for (const TerrainSegment& s : terrain.segments()) {
    lowest = first ? std::min(s.z0, s.z1) : std::min({lowest, s.z0, s.z1});
    first = false;
  }
  const double base = lowest - 0.1;
  const std::vector<PathPiece> pieces = pieces_over(laid.path(), terrain.start_x(), terrain.end_x());
  std::vector<Shape> shapes;
  std::size_t piece_count = 0;
  glm::dvec2 low{1e300}, high{-1e300};  // the strip's extent on the ground plane
  for (const TerrainSegment& segment : terrain.segments()) {
    if (!segment.solid || segment.x1 <= segment.x0) continue;
    const glm::dvec3 colour = piece_count++ % 2 == 0 ? stone_a : stone_b;
    for (const PathPiece& piece : pieces) {
      const double a = std::max(segment.x0, piece.s0), b = std::min(segment.x1, piece.s0 + piece.length);
      if (b - a <= 1e-9) continue;
      shapes.push_back(segment_over_piece(segment, piece, a, b, laid.half_width(), base, colour));
      for (const glm::dvec3& p : shapes.back().points) {
        low = glm::min(low, glm::dvec2{p.x, p.z});
        high = glm::max(high, glm::dvec2{p.x, p.z});
      }
    }
  }
  if (shapes.empty()) low = high = glm::dvec2{0};
  const double reach = 500;
  const glm::dvec2 centre = 0.5 * (low + high);
  shapes.push_back(box_between({centre.x - reach, base - 0.05, centre.y - reach},
                               {centre.x + reach, base - 0.002, centre.y + reach}, ground_colour));
  shapes.push_back(ground_grid_over(std::floor(low.x) - 15, std::ceil(high.x) + 15, std::floor(low.y) - 20,
                                    std::ceil(high.y) + 20, base + 0.005));
  return shapes;
}

// ---- A path across a height field ------------------------------------------------------------------------

const glm::dvec3 field_colour{0.42, 0.55, 0.33}, field_side_colour{0.58, 0.47, 0.35},
    trail_colour{0.62, 0.52, 0.38};

// The field as an ElevationGrid. Engine x, y, z are scene Z, X, Y (DESIGN.md), so the grid's scene X runs
// along the engine's y (its xDimension is the field's y count) and its scene Z along the engine's x; grid
// point (i', j') of the ElevationGrid is the field's (j', i'). X3D leaves open along which diagonal a browser
// splits each quad: the drawn surface can differ from the field's triangles inside a cell (the walk is checked
// against the field, not the drawing).
Shape field_grid(const HeightField& field) {
  const HeightGrid& g = field.grid();
  Shape s;
  s.kind = Shape::Kind::elevation_grid;
  s.colour = field_colour;
  s.translation = scene_point(g.origin, 0);
  s.grid.x_count = g.y_count;
  s.grid.z_count = g.x_count;
  s.grid.x_spacing = g.y_spacing;
  s.grid.z_spacing = g.x_spacing;
  s.grid.heights.reserve(g.heights.size());
  for (std::size_t i = 0; i < g.x_count; ++i)
    for (std::size_t j = 0; j < g.y_count; ++j) s.grid.heights.push_back(g.heights[i + j * g.x_count]);
  return s;
}

// The path's strip drawn on the field: a ribbon of the strip's width 1 cm above the field, a station every
// 10 cm of arc length and five points across (so it follows the field's creases closely), drawn from both
// sides.
Shape trail_on_field(const PathTerrain& laid) {
  const GroundPath& path = laid.path();
  const HeightField& field = *laid.field();
  Shape s;
  s.kind = Shape::Kind::faces;
  s.colour = trail_colour;
  constexpr int across = 5;
  const std::size_t stations = 2 + static_cast<std::size_t>(std::ceil(path.length() / 0.1));
  for (std::size_t i = 0; i < stations; ++i) {
    const PathPoint at = path.at(path.length() * static_cast<double>(i) / static_cast<double>(stations - 1));
    for (int c = 0; c < across; ++c) {
      const double offset = laid.half_width() * (1 - 2.0 * c / (across - 1));  // left edge to right edge
      const glm::dvec2 p = at.position + offset * left_of(at.heading);
      s.points.push_back(scene_point(p, field.height_at(p) + 0.01));
    }
    if (i == 0) continue;
    const int a = across * static_cast<int>(i - 1), b = a + across;
    for (int c = 0; c + 1 < across; ++c)
      s.index.insert(s.index.end(), {a + c, a + c + 1, b + c + 1, b + c, -1});
  }
  return s;
}

// The field's sides: a wall from each border grid point down to `base`, once round the border, so the field
// does not float where its edge stands above the ground (the side cameras look under it otherwise).
Shape field_sides(const HeightField& field, double base) {
  const HeightGrid& g = field.grid();
  std::vector<std::pair<std::size_t, std::size_t>> ring;  // (i, j) round the border, each point once
  for (std::size_t i = 0; i < g.x_count; ++i) ring.emplace_back(i, 0);
  for (std::size_t j = 1; j < g.y_count; ++j) ring.emplace_back(g.x_count - 1, j);
  for (std::size_t i = g.x_count - 1; i-- > 0;) ring.emplace_back(i, g.y_count - 1);
  for (std::size_t j = g.y_count - 1; j-- > 1;) ring.emplace_back(0, j);
  Shape s;
  s.kind = Shape::Kind::faces;
  s.colour = field_side_colour;
  for (const auto& [i, j] : ring) {
    const glm::dvec2 p =
        g.origin + glm::dvec2{g.x_spacing * static_cast<double>(i), g.y_spacing * static_cast<double>(j)};
    s.points.push_back(scene_point(p, g.heights[i + j * g.x_count]));
    s.points.push_back(scene_point(p, base));
  }
  const int n = static_cast<int>(ring.size());
  for (int k = 0; k < n; ++k) {
    const int a = 2 * k, b = 2 * ((k + 1) % n);
    s.index.insert(s.index.end(), {a, b, b + 1, a + 1, -1});
  }
  return s;
}

// The terrain of a path across a height field: the field, the strip on it, and the ground (as along a path)
// 10 cm below the field's lowest point.
std::vector<Shape> field_terrain_shapes(const PathTerrain& laid) {
  const HeightField& field = *laid.field();
  const double base = *std::min_element(field.grid().heights.begin(), field.grid().heights.end()) - 0.1;
  std::vector<Shape> shapes{field_grid(field), field_sides(field, base), trail_on_field(laid)};
  const glm::dvec3 low = scene_point(field.min_corner(), 0), high = scene_point(field.max_corner(), 0);
  const double reach = 500;
  const glm::dvec2 centre{0.5 * (low.x + high.x), 0.5 * (low.z + high.z)};
  shapes.push_back(box_between({centre.x - reach, base - 0.05, centre.y - reach},
                               {centre.x + reach, base - 0.002, centre.y + reach}, ground_colour));
  shapes.push_back(ground_grid_over(std::floor(low.x) - 15, std::ceil(high.x) + 15, std::floor(low.z) - 20,
                                    std::ceil(high.z) + 20, base + 0.005));
  return shapes;
}

// The first frame from a footstep's landing until the foot lifts again in which it stands flat, or none.
std::optional<std::size_t> flat_frame(const Motion& motion, const Footstep& step) {
  auto k =
      static_cast<std::size_t>(std::lower_bound(motion.frames.begin(), motion.frames.end(), step.time - 1e-9,
                                                [](const Frame& f, double t) { return f.time < t; }) -
                               motion.frames.begin());
  for (bool landed = false; k < motion.frames.size(); ++k) {
    const Contact c = motion.frames[k].contact(step.foot);
    if (c == Contact::flat) return k;
    if (c != Contact::none) landed = true;
    if (c == Contact::none && landed) break;
  }
  return std::nullopt;
}

// Footstep markers on the path: each a thin slab under the sole, lying as the sole lies where the foot stands
// flat on its foothold (walk_pose of that frame: over a height field the foot's correction, tilted to the
// field and lifted onto it, so the marker lies on the field, pitched up a slope and rolled across one, as a
// footprint would, 3 mm above it; on a level profile the foothold's heading, level). A foothold the foot
// never stands flat on (a walk cut short) gets footholds_on_path's ankle and heading, level at the foothold's
// height. A choice: before, over a field a marker was level at the field's height under its middle, 3 cm
// into a 12 degree ramp at one end and 3 cm above it at the other, and placed from the straight walk's ankle
// (the foot stands beside the path, where the correction moves it: about 1 cm at 10 degrees of roll).
std::vector<Shape> path_footstep_markers(const Motion& motion, const PathTerrain& laid) {
  const GroundPath& path = laid.path();
  const Body& body = motion.body;
  const double heel = body.geometry.heel_length + 0.01, toe = body.geometry.toe_length + 0.01;
  std::vector<Shape> markers;
  const std::vector<PlaneFoothold> holds = footholds_on_path(motion, path);
  for (std::size_t i = 0; i < holds.size() && i < motion.footsteps.size(); ++i) {
    const PlaneFoothold& hold = holds[i];
    const glm::dvec3 colour =
        hold.foot == Foot::left ? glm::dvec3{0.15, 0.35, 0.95} : glm::dvec3{0.95, 0.3, 0.1};
    Shape m = box_between({-0.06, -0.002, -0.5 * (heel + toe)}, {0.06, 0.002, 0.5 * (heel + toe)}, colour);
    m.transparency = 0.3;
    if (const std::optional<std::size_t> k = flat_frame(motion, motion.footsteps[i])) {
      const SkeletonPose pose = walk_pose(body, motion, *k, &laid);
      const LegRotations& r = pose.leg(hold.foot);
      const glm::dquat sole = glm::normalize(pose.pelvis_rotation * r.hip * r.knee * r.ankle);
      const glm::dvec3 forward = sole * glm::dvec3{1, 0, 0}, up = sole * glm::dvec3{0, 0, 1};
      const glm::dvec3 ankle = skeleton_points(body, pose).leg(hold.foot).ankle;
      const glm::dvec3 centre =
          ankle - body.geometry.ankle_height * up + 0.5 * (toe - heel) * forward + 0.003 * up;
      m.translation = to_scene(centre);
      // The sole's turn in the scene frame: the engine's axes are the scene's z, x, y (a proper rotation).
      const glm::dquat q = sole.w < 0 ? -sole : sole;
      const glm::dvec3 v{q.x, q.y, q.z};
      const double sine = glm::length(v);
      m.angle = 2 * std::atan2(sine, q.w);
      m.axis = sine > 1e-12 ? to_scene(v / sine) : glm::dvec3{0, 1, 0};
    } else {
      const glm::dvec2 centre =
          glm::dvec2{hold.ankle.x, hold.ankle.y} + 0.5 * (toe - heel) * heading_direction(hold.heading);
      m.translation = scene_point(centre, motion.footsteps[i].hold.height + 0.003);
      m.axis = {0, 1, 0};
      m.angle = hold.heading;  // the box's length (its z) along the foot (scene z is engine x)
    }
    markers.push_back(m);
  }
  return markers;
}

Shape path_pelvis_path(const Motion& motion, const PathTerrain& laid) {
  Shape line;
  line.kind = Shape::Kind::lines;
  line.colour = {0.9, 0.1, 0.6};
  for (std::size_t k = 0; k < motion.frames.size(); ++k)
    line.points.push_back(to_scene(walk_pose(motion.body, motion, k, &laid).pelvis));
  return line;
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
template <class T>
std::vector<T> low_passed(std::vector<T> path, double fps, double window) {
  const auto half = static_cast<std::ptrdiff_t>(std::lround(0.5 * window * fps));
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<T> sum(path.size() + 1, T{0});
    for (std::size_t i = 0; i < path.size(); ++i) sum[i + 1] = sum[i] + path[i];
    const auto n = static_cast<std::ptrdiff_t>(path.size());
    std::vector<T> out(path.size());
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
std::vector<glm::dvec2> smoothed_pelvis(const Motion& motion, double window) {
  std::vector<glm::dvec2> path;
  for (const Frame& f : motion.frames) path.push_back(f.pelvis);
  return low_passed(std::move(path), motion.fps, window);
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

// The frames' picks for the camera's keys: four a second, and the last frame.
std::vector<std::size_t> camera_picks(const Motion& motion) {
  const std::size_t every = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(motion.fps / 4)));
  std::vector<std::size_t> picks;
  for (std::size_t i = 0; i < motion.frames.size(); i += every) picks.push_back(i);
  if (picks.back() + 1 != motion.frames.size()) picks.push_back(motion.frames.size() - 1);
  return picks;
}

// The following camera on a path: as on a straight walk beside the walker on its right, level with the middle
// of the figure, looking across the walk at the path point of the pelvis's arc length. The arc length, the
// pelvis height and the path's heading there are low-passed together as smoothed_pelvis does (so the camera
// glides into and out of a turn instead of starting to swing where the arc starts), and the orientation turns
// with the heading.
void path_follow_tracks(const Motion& motion, const GroundPath& path, double hip_height, Scene& scene) {
  const double stature = hip_height / 0.53, distance = follow_distance(stature);
  std::vector<glm::dvec3> along;  // (arc length, pelvis height, heading), heading unwrapped
  for (const Frame& f : motion.frames) {
    double heading = path.at(f.pelvis.x).heading;
    if (!along.empty())
      heading = along.back().z + std::remainder(heading - along.back().z, 2 * std::numbers::pi);
    along.push_back({f.pelvis.x, f.pelvis.y, heading});
  }
  along = low_passed(std::move(along), motion.fps, 1.2);
  for (std::size_t i : camera_picks(motion)) {
    const double key = std::clamp(motion.frames[i].time / motion.duration, 0.0, 1.0);
    if (!scene.follow_position.key.empty() && key <= scene.follow_position.key.back()) continue;
    const glm::dvec2 at = path.at(along[i].x).position;
    const double height = along[i].y - hip_height + 0.5 * stature;
    const glm::dvec3 centre = scene_point(at, height);
    const glm::dvec3 camera = scene_point(at - distance * left_of(along[i].z), height);
    const ViewpointModel view = look_at("follow", "", camera, centre);
    glm::dquat turn = glm::angleAxis(view.angle, view.axis);
    if (!scene.follow_orientation.value.empty() && glm::dot(scene.follow_orientation.value.back(), turn) < 0)
      turn = -turn;
    scene.follow_centre.key.push_back(key);
    scene.follow_centre.value.push_back(centre);
    scene.follow_position.key.push_back(key);
    scene.follow_position.value.push_back(camera);
    scene.follow_orientation.key.push_back(key);
    scene.follow_orientation.value.push_back(turn);
  }
  const auto hold_ends = [](auto& track) {
    if (track.key.front() > 0) {
      track.key.insert(track.key.begin(), 0.0);
      track.value.insert(track.value.begin(), track.value.front());
    }
    if (track.key.back() < 1) {
      track.key.push_back(1.0);
      track.value.push_back(track.value.back());
    }
  };
  hold_ends(scene.follow_position);
  hold_ends(scene.follow_centre);
  hold_ends(scene.follow_orientation);
}

// The overview cameras of a walk along a path: as on a straight walk, in the frame of the walk's chord (its
// first pelvis position to its last; the first heading when the walk ends near where it began), so the
// three-quarter view comes from ahead-left and above and the side view from the walker's right, both far
// enough back to hold the whole walk, its breadth across the chord included.
std::vector<ViewpointModel> path_viewpoints(const Motion& motion, const PathTerrain& laid, double hip_height,
                                            const Scene& scene) {
  const GroundPath& path = laid.path();
  std::vector<glm::dvec3> pelvis;
  for (std::size_t k = 0; k < motion.frames.size(); ++k)
    pelvis.push_back(walk_pose(motion.body, motion, k, &laid).pelvis);
  const glm::dvec2 chord = glm::dvec2(pelvis.back()) - glm::dvec2(pelvis.front());
  const glm::dvec2 forward =
      glm::length(chord) > 1 ? glm::normalize(chord) : heading_direction(path.at(0).heading);
  const glm::dvec2 left{-forward.y, forward.x};
  double along_lo = 1e300, along_hi = -1e300, across_lo = 1e300, across_hi = -1e300, bottom = 1e300,
         top = -1e300;
  for (const glm::dvec3& p : pelvis) {
    const glm::dvec2 g(p);
    along_lo = std::min(along_lo, glm::dot(g, forward));
    along_hi = std::max(along_hi, glm::dot(g, forward));
    across_lo = std::min(across_lo, glm::dot(g, left));
    across_hi = std::max(across_hi, glm::dot(g, left));
    bottom = std::min(bottom, p.z);
    top = std::max(top, p.z);
  }
  const double stature = hip_height / 0.53;
  const glm::dvec2 middle = 0.5 * (along_lo + along_hi) * forward + 0.5 * (across_lo + across_hi) * left;
  const glm::dvec3 centre = scene_point(middle, 0.5 * (bottom - hip_height + top - hip_height + stature));
  const double length = along_hi - along_lo, breadth = across_hi - across_lo, height = top - bottom + stature;
  const glm::dvec3 forward_scene = to_scene(glm::dvec3{forward, 0}),
                   left_scene = to_scene(glm::dvec3{left, 0});
  const glm::dvec3 up{0, 1, 0};
  std::vector<ViewpointModel> views;
  if (!scene.follow_centre.key.empty()) {
    ViewpointModel follow = look_at("follow", "Following the walker", scene.follow_position.value.front(),
                                    scene.follow_centre.value.front());
    views.push_back(follow);
  }
  const double wide = std::max({0.5 * length + 1.0, 0.5 * breadth + 1.0, 0.5 * height + 0.5}) * 1.05;
  const glm::dvec3 from_ahead = glm::normalize(0.60 * left_scene + 0.45 * up + 0.75 * forward_scene);
  const double ahead = std::max(4.0, wide / std::tan(field_of_view / 2) + 0.5 * std::max(length, breadth));
  views.push_back(
      look_at("three_quarter", "Three-quarter view from ahead", centre + from_ahead * ahead, centre));
  const double side = std::max(3.0, wide / std::tan(field_of_view / 2) + 0.5 * breadth);
  views.push_back(look_at("side", "Side view of the whole walk", centre - left_scene * side, centre));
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

namespace {

// The scene of a straight walk (no path) or of one along a path.
Result<Scene> scene_of(const Terrain& terrain, const PathTerrain* laid, const Motion& motion,
                       const SceneOptions& options) {
  if (auto status = check_inputs(motion, options); !status) return status.error();
  const GroundPath* path = laid ? &laid->path() : nullptr;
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
  Timelines full = sample_timelines(scene.humanoid, motion.body, motion, laid);
  scene.timelines = options.reduce_keys
                        ? reduce_keys(std::move(full), scene.humanoid, reduction_bounds(options))
                        : std::move(full);
  if (laid) {
    scene.terrain = laid->field() ? field_terrain_shapes(*laid) : path_terrain_shapes(*laid);
    if (options.markers) scene.markers = path_footstep_markers(motion, *laid);
    if (options.pelvis_path) scene.pelvis_path = path_pelvis_path(motion, *laid);
    path_follow_tracks(motion, *path, scene.humanoid.hip_height, scene);
    scene.viewpoints = path_viewpoints(motion, *laid, scene.humanoid.hip_height, scene);
    return scene;
  }
  scene.terrain = terrain_shapes(terrain, options.terrain_width_m);
  if (options.markers) scene.markers = footstep_markers(motion);
  if (options.pelvis_path) scene.pelvis_path = pelvis_path(motion);
  follow_tracks(motion, scene.humanoid.hip_height, scene);
  scene.viewpoints = viewpoints(motion, scene.humanoid.hip_height, scene);
  return scene;
}

}  // namespace

Result<Scene> build_scene(const Terrain& terrain, const Motion& motion, const SceneOptions& options) {
  return scene_of(terrain, nullptr, motion, options);
}

Result<Scene> build_scene(const PathTerrain& terrain, const Motion& motion, const SceneOptions& options) {
  return scene_of(terrain.profile(), &terrain, motion, options);
}

}  // namespace stride::x3d
