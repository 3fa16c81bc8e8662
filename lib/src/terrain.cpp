#include "stride/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace stride {

const char* to_string(TerrainFeature::Kind kind) {
  switch (kind) {
    case TerrainFeature::Kind::flat:
      return "flat";
    case TerrainFeature::Kind::step:
      return "step";
    case TerrainFeature::Kind::stairs:
      return "stairs";
    case TerrainFeature::Kind::block:
      return "block";
    case TerrainFeature::Kind::gap:
      return "gap";
    case TerrainFeature::Kind::profile:
      return "profile";
    case TerrainFeature::Kind::ramp:
      return "ramp";
  }
  return "?";
}

namespace {

using Flat = TerrainFeature::Flat;
using Step = TerrainFeature::Step;
using Stairs = TerrainFeature::Stairs;
using Block = TerrainFeature::Block;
using Gap = TerrainFeature::Gap;
using Profile = TerrainFeature::Profile;
using Ramp = TerrainFeature::Ramp;

bool finite_in_range(double v) { return std::isfinite(v) && std::abs(v) <= max_terrain_extent; }

// What is wrong with a coordinate or height that is not finite_in_range: "is not a finite number (nan)" or
// "is out of range (1e+308; at most 100000 m either way)".
std::string range_problem(double v) {
  char text[120];
  if (!std::isfinite(v)) {
    std::snprintf(text, sizeof text, "is not a finite number (%g)", v);
  } else {
    std::snprintf(text, sizeof text, "is out of range (%g; at most %g m either way)", v, max_terrain_extent);
  }
  return text;
}

// A feature's field and what is wrong with it.
struct Problem {
  std::string field, what;
};
using MaybeProblem = std::optional<Problem>;

MaybeProblem positive(double v, const char* field) {
  if (!std::isfinite(v)) return Problem{field, "must be a finite number"};
  if (v <= 0) return Problem{field, "must be greater than 0 (got " + std::to_string(v) + ")"};
  if (v > max_terrain_extent) return Problem{field, "is too large (over 100 km)"};
  return std::nullopt;
}

MaybeProblem nonzero_rise(double rise) {
  if (!finite_in_range(rise)) return Problem{"rise", range_problem(rise)};
  if (rise == 0) return Problem{"rise", "must not be 0"};
  return std::nullopt;
}

// Each kind's rules (terrain.hpp): the first broken one.
MaybeProblem problem(const Flat& f) { return positive(f.length, "length"); }
MaybeProblem problem(const Gap& f) { return positive(f.length, "length"); }
MaybeProblem problem(const Step& f) { return nonzero_rise(f.rise); }
MaybeProblem problem(const Stairs& f) {
  if (f.count < 1) return Problem{"count", "must be at least 1"};
  if (static_cast<std::size_t>(f.count) > max_terrain_segments) return Problem{"count", "is too large"};
  if (auto bad = nonzero_rise(f.rise)) return bad;
  return positive(f.tread, "tread");
}
MaybeProblem problem(const Block& f) {
  if (auto bad = positive(f.length, "length")) return bad;
  return positive(f.height, "height");
}
MaybeProblem problem(const Profile& f) {
  if (f.points.size() < 2) return Problem{"points", "needs at least two x h pairs"};
  for (std::size_t k = 0; k < f.points.size(); ++k) {
    for (double v : {f.points[k].x, f.points[k].y}) {
      if (!finite_in_range(v))
        return Problem{"points", "pair " + std::to_string(k + 1) + " " + range_problem(v)};
    }
    if (k > 0 && f.points[k].x < f.points[k - 1].x) {
      return Problem{"points", "x decreases at pair " + std::to_string(k + 1)};
    }
  }
  if (f.points.front().x != 0) return Problem{"points", "must start at x = 0"};
  if (f.points.back().x <= 0) return Problem{"points", "must span a positive length"};
  return std::nullopt;
}

MaybeProblem problem(const Ramp& f) {
  if (auto bad = positive(f.length, "length")) return bad;
  if (auto bad = nonzero_rise(f.rise)) return bad;
  if (std::abs(f.rise) > max_ramp_slope * f.length) {
    char text[160];
    std::snprintf(text, sizeof text, "is steeper than any foot can stand on (%.1f degrees; at most 45)",
                  std::atan(std::abs(f.rise) / f.length) * 180 / 3.14159265358979323846);
    return Problem{"rise", text};
  }
  return std::nullopt;
}

// How many segments a valid feature adds (at most), counted before any is made.
std::size_t segment_count(const Flat&) { return 1; }
std::size_t segment_count(const Gap&) { return 1; }
std::size_t segment_count(const Step&) { return 0; }
std::size_t segment_count(const Stairs& f) { return static_cast<std::size_t>(f.count); }
std::size_t segment_count(const Block&) { return 1; }
std::size_t segment_count(const Profile& f) { return f.points.size(); }
std::size_t segment_count(const Ramp&) { return 1; }

// The profile being laid: where the next feature starts and the segments so far.
struct Layer {
  double x = 0, z = 0;
  int feature = -1;  // the index of the feature being laid
  std::vector<TerrainSegment> segments;

  void level(double length, double height, bool solid = true) {
    segments.push_back({x, x + length, height, height, solid, feature});
    x += length;
  }
};

// Appends the segments of a run of absolute points (x not decreasing).
void append_polyline(Layer& layer, const std::vector<glm::dvec2>& points) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    const glm::dvec2 a = points[i - 1], b = points[i];
    if (b.x == a.x) continue;  // a vertical jump: the two neighbouring segments meet at this x
    layer.segments.push_back(TerrainSegment{a.x, b.x, a.y, b.y, true, layer.feature});
  }
}

// Each kind laid at the layer's end.
void lay(const Flat& f, Layer& layer) { layer.level(f.length, layer.z); }
void lay(const Gap& f, Layer& layer) { layer.level(f.length, layer.z - gap_depth, false); }
void lay(const Step& f, Layer& layer) { layer.z += f.rise; }
void lay(const Stairs& f, Layer& layer) {
  for (int k = 0; k < f.count; ++k) {
    layer.z += f.rise;
    layer.level(f.tread, layer.z);
  }
}
void lay(const Block& f, Layer& layer) { layer.level(f.length, layer.z + f.height); }
void lay(const Ramp& f, Layer& layer) {
  layer.segments.push_back({layer.x, layer.x + f.length, layer.z, layer.z + f.rise, true, layer.feature});
  layer.x += f.length;
  layer.z += f.rise;
}
void lay(const Profile& f, Layer& layer) {
  std::vector<glm::dvec2> absolute;
  absolute.reserve(f.points.size() + 1);
  // The profile's heights are relative to where it starts; a first height other than 0 is a jump.
  absolute.push_back({layer.x, layer.z + f.points.front().y});
  for (const glm::dvec2& p : f.points) absolute.push_back({layer.x + p.x, layer.z + p.y});
  append_polyline(layer, absolute);
  layer.x += f.points.back().x;
  layer.z += f.points.back().y;
}

Error feature_error(std::size_t index, const TerrainFeature& f, const std::string& field,
                    const std::string& what) {
  const std::string name = "terrain feature " + std::to_string(index + 1) + " (" + to_string(f.kind()) + ")" +
                           (field.empty() ? "" : ": " + field);
  return Error::invalid_argument(name, name + " " + what);
}

// The list as a whole and the start: what from_features refuses before looking at any feature.
std::optional<Error> list_problem(std::span<const TerrainFeature> features, double start_x,
                                  double start_height) {
  if (features.empty()) return Error::invalid_argument("terrain", "terrain has no features");
  if (features.size() > max_terrain_features) {
    return Error::invalid_argument("terrain", "terrain has " + std::to_string(features.size()) +
                                                  " features; at most " +
                                                  std::to_string(max_terrain_features) + " are allowed");
  }
  for (const auto& [v, name] : {std::pair{start_x, "start_x"}, std::pair{start_height, "start_height"}}) {
    if (!finite_in_range(v)) {
      return Error::invalid_argument(name, std::string("terrain ") + name + " " + range_problem(v));
    }
  }
  return std::nullopt;
}

}  // namespace

Result<Terrain> Terrain::from_features(std::span<const TerrainFeature> features, double start_x,
                                       double start_height) {
  if (auto bad = list_problem(features, start_x, start_height)) return *bad;
  Layer layer{start_x, start_height, -1, {}};
  std::size_t total_segments = 0;
  for (std::size_t i = 0; i < features.size(); ++i) {
    const TerrainFeature& f = features[i];
    if (f.shape.valueless_by_exception()) {
      return Error::invalid_argument("terrain feature " + std::to_string(i + 1) + ": kind",
                                     "terrain feature " + std::to_string(i + 1) + " has no kind");
    }
    const auto bad = std::visit([](const auto& kind) { return problem(kind); }, f.shape);
    if (bad) return feature_error(i, f, bad->field, bad->what);
    total_segments += std::visit([](const auto& kind) { return segment_count(kind); }, f.shape);
    if (total_segments > max_terrain_segments) {
      return feature_error(
          i, f, "", "makes the terrain longer than " + std::to_string(max_terrain_segments) + " segments");
    }
    layer.feature = static_cast<int>(i);
    std::visit([&](const auto& kind) { lay(kind, layer); }, f.shape);
    if (!finite_in_range(layer.x) || !finite_in_range(layer.z)) {
      return feature_error(i, f, "", "takes the terrain beyond 100 km");
    }
  }
  if (layer.segments.empty()) {
    return Error::invalid_argument("terrain", "terrain has no length (only steps)");
  }
  return Terrain(std::move(layer.segments));
}

Result<Terrain> Terrain::from_points(std::span<const glm::dvec2> points) {
  if (points.size() < 2) {
    return Error::invalid_argument("terrain", "terrain needs at least two points");
  }
  if (points.size() > max_terrain_segments) {
    return Error::invalid_argument("terrain", "terrain has too many points");
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    for (double v : {points[k].x, points[k].y}) {
      if (!finite_in_range(v)) {
        return Error::invalid_argument("terrain",
                                       "terrain point " + std::to_string(k + 1) + " " + range_problem(v));
      }
    }
    if (k > 0 && points[k].x < points[k - 1].x) {
      return Error::invalid_argument("terrain", "terrain point " + std::to_string(k + 1) + ": x decreases")
          .at_x(points[k].x);
    }
  }
  Layer layer;
  append_polyline(layer, {points.begin(), points.end()});
  if (layer.segments.empty()) {
    return Error::invalid_argument("terrain", "terrain points span no length");
  }
  return Terrain(std::move(layer.segments));
}

double SupportLine::pitch() const { return std::atan2(z1 - z0, x1 - x0); }

namespace {
// Whether segment s continues the straight run `run` (it starts where the run ends, on its line). Level runs
// join only at exactly the same height (as level_surfaces always did); sloped ones within a nanometre per
// metre of slope and a nanometre of height, so a section through one plane of a height field, cut at its grid
// lines with rounding, stays one run.
bool continues(const SupportLine& run, const TerrainSegment& s) {
  if (run.x1 != s.x0) return false;
  if (run.level() || s.level()) return run.level() && s.level() && run.z1 == s.z0;
  constexpr double tolerance = 1e-9;
  const double run_slope = (run.z1 - run.z0) / (run.x1 - run.x0), slope = (s.z1 - s.z0) / (s.x1 - s.x0);
  return std::abs(run.z1 - s.z0) <= tolerance && std::abs(run_slope - slope) <= tolerance;
}

// Terrain::support_surfaces: the solid segments of some length joined into straight runs.
std::vector<SupportLine> straight_runs(const std::vector<TerrainSegment>& segments) {
  std::vector<SupportLine> runs;
  for (const TerrainSegment& s : segments) {
    if (!s.solid || !(s.x1 > s.x0)) continue;
    if (!runs.empty() && continues(runs.back(), s)) {
      runs.back().x1 = s.x1;
      runs.back().z1 = s.z1;
    } else {
      runs.push_back({s.x0, s.x1, s.z0, s.z1});
    }
  }
  return runs;
}
}  // namespace

Terrain::Terrain(std::vector<TerrainSegment> segments)
    : segments_(std::move(segments)), runs_(straight_runs(segments_)) {}

std::size_t Terrain::segment_index(double x) const {
  auto it = std::lower_bound(segments_.begin(), segments_.end(), x,
                             [](const TerrainSegment& s, double value) { return s.x1 < value; });
  if (it == segments_.end()) return segments_.size() - 1;
  return static_cast<std::size_t>(it - segments_.begin());
}

namespace {
double height_on(const TerrainSegment& s, double x) {
  if (s.x1 == s.x0) return std::max(s.z0, s.z1);
  // Level: what the interpolation below gives for any x, bit for bit (t * +0 is +0, so z0 + 0.0; a -0.0 height
  // comes out +0.0 there too), without its division. Every tread, landing and floor is level.
  if (s.z0 == s.z1) return s.z0 + 0.0;
  const double t = std::clamp((x - s.x0) / (s.x1 - s.x0), 0.0, 1.0);
  return s.z0 + t * (s.z1 - s.z0);
}
}  // namespace

double Terrain::height_at(double x) const {
  if (std::isnan(x)) return x;
  std::size_t i = segment_index(x);
  double h = height_on(segments_[i], x);
  // At a shared vertex the next segment may be higher (a riser): take the higher side.
  if (i + 1 < segments_.size() && segments_[i + 1].x0 <= x) h = std::max(h, height_on(segments_[i + 1], x));
  return h;
}

double Terrain::clearance(glm::dvec2 p) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return std::numeric_limits<double>::quiet_NaN();
  return p.y - height_at(p.x);
}

double Terrain::lowest_clearance(glm::dvec2 a, glm::dvec2 b) const {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (b.x < a.x) std::swap(a, b);
  auto line_z = [&](double x) {
    return b.x == a.x ? std::min(a.y, b.y) : a.y + (x - a.x) / (b.x - a.x) * (b.y - a.y);
  };
  // height_at for x that never decrease: the segment it would search for only moves forward, so a cursor
  // walks to it (this query runs for every sample of every swing curve tried).
  const TerrainSegment* const segments = segments_.data();
  const std::size_t count = segments_.size();
  const std::size_t first = segment_index(a.x);
  std::size_t cursor = first;
  auto height = [&](double x) {
    while (cursor + 1 < count && segments[cursor].x1 < x) ++cursor;
    double h = height_on(segments[cursor], x);
    if (cursor + 1 < count && segments[cursor + 1].x0 <= x)
      h = std::max(h, height_on(segments[cursor + 1], x));
    return h;
  };
  double lowest = a.y - height(a.x);
  // The difference is linear between terrain vertices, so its minimum is at a vertex or an end. A vertex two
  // segments share (x1 of one is x0 of the next) is measured once: height(x) is the same for the same x.
  double previous_end = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = first; i < count && segments[i].x0 <= b.x; ++i) {
    const double x0 = segments[i].x0, x1 = segments[i].x1;
    if (x0 >= a.x && x0 != previous_end) lowest = std::min(lowest, line_z(x0) - height(x0));
    if (x1 >= a.x && x1 <= b.x) lowest = std::min(lowest, line_z(x1) - height(x1));
    previous_end = x1;
  }
  return std::min(lowest, b.y - height(b.x));
}

std::vector<TerrainSegment> Terrain::level_surfaces() const {
  std::vector<TerrainSegment> surfaces;
  for (const TerrainSegment& s : segments_) {
    if (!s.solid || !s.level()) continue;
    if (!surfaces.empty() && surfaces.back().x1 == s.x0 && surfaces.back().z1 == s.z0) {
      surfaces.back().x1 = s.x1;
    } else {
      surfaces.push_back(s);
    }
  }
  return surfaces;
}

std::optional<double> Terrain::support_height(double heel_x, double toe_x, double edge_margin) const {
  if (!std::isfinite(heel_x) || !std::isfinite(toe_x) || !std::isfinite(edge_margin) || toe_x < heel_x) {
    return std::nullopt;
  }
  // A micrometre of tolerance, so that a foot that fits a tread exactly is not refused by rounding.
  constexpr double tolerance = 1e-6;
  const double from = heel_x - edge_margin + tolerance, to = toe_x + edge_margin - tolerance;
  if (from < start_x() || to > end_x()) return std::nullopt;
  std::size_t i = segment_index(from);
  // segment_index gives the first segment with x1 >= from; if from sits exactly on its end, the surface is
  // the next one.
  if (segments_[i].x1 == from && i + 1 < segments_.size()) ++i;
  const TerrainSegment& first = segments_[i];
  if (!first.solid || !first.level()) return std::nullopt;
  const double z = first.z0;
  double covered = first.x1;
  for (std::size_t k = i + 1; covered < to && k < segments_.size(); ++k) {
    const TerrainSegment& s = segments_[k];
    if (!s.solid || !s.level() || s.z0 != z || s.x0 != covered) return std::nullopt;
    covered = s.x1;
  }
  if (covered < to) return std::nullopt;
  return z;
}

}  // namespace stride

namespace stride {

std::vector<SupportLine> Terrain::support_surfaces() const { return runs_; }

std::optional<SupportLine> Terrain::support_surface_at(double x) const {
  if (!std::isfinite(x)) return std::nullopt;
  // The first run ending at or after x; at a shared end the one starting there (a foot's x is inside its run).
  auto it = std::lower_bound(runs_.begin(), runs_.end(), x,
                             [](const SupportLine& r, double value) { return r.x1 < value; });
  if (it != runs_.end() && it->x1 == x && it + 1 != runs_.end() && (it + 1)->x0 == x) ++it;
  if (it == runs_.end() || it->x0 > x) return std::nullopt;
  // At a vertical jump the higher side is the surface (height_at); a run whose end sits below it holds nothing.
  if (std::abs(it->height_at(x) - height_at(x)) > 1e-9) return std::nullopt;
  return *it;
}

std::optional<SupportLine> Terrain::support_line(double heel_x, double toe_x, double edge_margin) const {
  if (!std::isfinite(heel_x) || !std::isfinite(toe_x) || !std::isfinite(edge_margin) || toe_x < heel_x) {
    return std::nullopt;
  }
  // support_height's tolerance: a foot that fits a run exactly is not refused by rounding.
  constexpr double tolerance = 1e-6;
  const double from = heel_x - edge_margin + tolerance, to = toe_x + edge_margin - tolerance;
  if (from < start_x() || to > end_x()) return std::nullopt;
  auto it = std::lower_bound(runs_.begin(), runs_.end(), from,
                             [](const SupportLine& r, double value) { return r.x1 < value; });
  if (it != runs_.end() && it->x1 == from && it + 1 != runs_.end()) ++it;
  if (it == runs_.end() || it->x0 > from || it->x1 < to) return std::nullopt;
  return *it;
}

}  // namespace stride
