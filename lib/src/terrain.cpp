#include "stride/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace stride {

TerrainFeature TerrainFeature::flat(double length) {
  TerrainFeature f;
  f.kind = Kind::flat;
  f.length = length;
  return f;
}
TerrainFeature TerrainFeature::step(double rise) {
  TerrainFeature f;
  f.kind = Kind::step;
  f.rise = rise;
  return f;
}
TerrainFeature TerrainFeature::stairs(int count, double rise, double tread) {
  TerrainFeature f;
  f.kind = Kind::stairs;
  f.count = count;
  f.rise = rise;
  f.tread = tread;
  return f;
}
TerrainFeature TerrainFeature::block(double length, double height) {
  TerrainFeature f;
  f.kind = Kind::block;
  f.length = length;
  f.height = height;
  return f;
}
TerrainFeature TerrainFeature::gap(double length) {
  TerrainFeature f;
  f.kind = Kind::gap;
  f.length = length;
  return f;
}
TerrainFeature TerrainFeature::profile(std::vector<glm::dvec2> points) {
  TerrainFeature f;
  f.kind = Kind::profile;
  f.points = std::move(points);
  return f;
}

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
  }
  return "?";
}

namespace {

Error feature_error(std::size_t index, const TerrainFeature& f, const std::string& field,
                    const std::string& what) {
  const std::string name = "terrain feature " + std::to_string(index + 1) + " (" + to_string(f.kind) + ")" +
                           (field.empty() ? "" : ": " + field);
  return Error::invalid_argument(name, name + " " + what);
}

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

bool valid_kind(TerrainFeature::Kind kind) {
  switch (kind) {
    case TerrainFeature::Kind::flat:
    case TerrainFeature::Kind::step:
    case TerrainFeature::Kind::stairs:
    case TerrainFeature::Kind::block:
    case TerrainFeature::Kind::gap:
    case TerrainFeature::Kind::profile:
      return true;
  }
  return false;
}

// Appends the segments of a run of absolute points (x not decreasing) to `out`.
void append_polyline(std::vector<TerrainSegment>& out, const std::vector<glm::dvec2>& points, bool solid,
                     int feature) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    const glm::dvec2 a = points[i - 1], b = points[i];
    if (b.x == a.x) continue;  // a vertical jump: the two neighbouring segments meet at this x
    out.push_back(TerrainSegment{a.x, b.x, a.y, b.y, solid, feature});
  }
}

}  // namespace

Result<Terrain> Terrain::from_features(std::span<const TerrainFeature> features, double start_x,
                                       double start_height) {
  if (features.empty()) {
    return Error::invalid_argument("terrain", "terrain has no features");
  }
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
  std::vector<TerrainSegment> segments;
  double x = start_x, z = start_height;
  std::size_t total_segments = 0;
  for (std::size_t i = 0; i < features.size(); ++i) {
    const TerrainFeature& f = features[i];
    const int index = static_cast<int>(i);
    if (!valid_kind(f.kind)) {
      // An enum value cast from an out-of-range int: name the feature by its number and the value.
      return Error::invalid_argument("terrain feature " + std::to_string(i + 1) + ": kind",
                                     "terrain feature " + std::to_string(i + 1) + " has an invalid kind (" +
                                         std::to_string(static_cast<int>(f.kind)) +
                                         "; not flat, step, stairs, block, gap or profile)");
    }
    auto need_positive = [&](double v, const char* field) -> std::optional<Error> {
      if (!std::isfinite(v)) return feature_error(i, f, field, "must be a finite number");
      if (v <= 0) return feature_error(i, f, field, "must be greater than 0 (got " + std::to_string(v) + ")");
      if (v > max_terrain_extent) return feature_error(i, f, field, "is too large (over 100 km)");
      return std::nullopt;
    };
    std::optional<Error> bad;
    switch (f.kind) {
      case TerrainFeature::Kind::flat:
      case TerrainFeature::Kind::gap:
        if ((bad = need_positive(f.length, "length"))) return *bad;
        total_segments += 1;
        break;
      case TerrainFeature::Kind::step:
        if (!finite_in_range(f.rise)) return feature_error(i, f, "rise", range_problem(f.rise));
        if (f.rise == 0) return feature_error(i, f, "rise", "must not be 0");
        break;
      case TerrainFeature::Kind::stairs:
        if (f.count < 1) return feature_error(i, f, "count", "must be at least 1");
        if (static_cast<std::size_t>(f.count) > max_terrain_segments) {
          return feature_error(i, f, "count", "is too large");
        }
        if (!finite_in_range(f.rise)) return feature_error(i, f, "rise", range_problem(f.rise));
        if (f.rise == 0) return feature_error(i, f, "rise", "must not be 0");
        if ((bad = need_positive(f.tread, "tread"))) return *bad;
        total_segments += static_cast<std::size_t>(f.count);
        break;
      case TerrainFeature::Kind::block:
        if ((bad = need_positive(f.length, "length"))) return *bad;
        if ((bad = need_positive(f.height, "height"))) return *bad;
        total_segments += 1;
        break;
      case TerrainFeature::Kind::profile:
        if (f.points.size() < 2) return feature_error(i, f, "points", "needs at least two x h pairs");
        for (std::size_t k = 0; k < f.points.size(); ++k) {
          for (double v : {f.points[k].x, f.points[k].y}) {
            if (!finite_in_range(v)) {
              return feature_error(i, f, "points", "pair " + std::to_string(k + 1) + " " + range_problem(v));
            }
          }
          if (k > 0 && f.points[k].x < f.points[k - 1].x) {
            return feature_error(i, f, "points", "x decreases at pair " + std::to_string(k + 1));
          }
        }
        if (f.points.front().x != 0) return feature_error(i, f, "points", "must start at x = 0");
        if (f.points.back().x <= 0) return feature_error(i, f, "points", "must span a positive length");
        total_segments += f.points.size();
        break;
    }
    if (total_segments > max_terrain_segments) {
      return feature_error(
          i, f, "", "makes the terrain longer than " + std::to_string(max_terrain_segments) + " segments");
    }
    switch (f.kind) {
      case TerrainFeature::Kind::flat:
        segments.push_back({x, x + f.length, z, z, true, index});
        x += f.length;
        break;
      case TerrainFeature::Kind::gap:
        segments.push_back({x, x + f.length, z - gap_depth, z - gap_depth, false, index});
        x += f.length;
        break;
      case TerrainFeature::Kind::step:
        z += f.rise;
        break;
      case TerrainFeature::Kind::stairs:
        for (int k = 0; k < f.count; ++k) {
          z += f.rise;
          segments.push_back({x, x + f.tread, z, z, true, index});
          x += f.tread;
        }
        break;
      case TerrainFeature::Kind::block:
        segments.push_back({x, x + f.length, z + f.height, z + f.height, true, index});
        x += f.length;
        break;
      case TerrainFeature::Kind::profile: {
        std::vector<glm::dvec2> absolute;
        absolute.reserve(f.points.size() + 1);
        // The profile's heights are relative to where it starts; a first height other than 0 is a jump.
        absolute.push_back({x, z + f.points.front().y});
        for (const glm::dvec2& p : f.points) absolute.push_back({x + p.x, z + p.y});
        append_polyline(segments, absolute, true, index);
        x += f.points.back().x;
        z += f.points.back().y;
        break;
      }
    }
    if (!finite_in_range(x) || !finite_in_range(z)) {
      return feature_error(i, f, "", "takes the terrain beyond 100 km");
    }
  }
  if (segments.empty()) {
    return Error::invalid_argument("terrain", "terrain has no length (only steps)");
  }
  return Terrain(std::move(segments));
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
  std::vector<TerrainSegment> segments;
  append_polyline(segments, {points.begin(), points.end()}, true, -1);
  if (segments.empty()) {
    return Error::invalid_argument("terrain", "terrain points span no length");
  }
  return Terrain(std::move(segments));
}

std::size_t Terrain::segment_index(double x) const {
  auto it = std::lower_bound(segments_.begin(), segments_.end(), x,
                             [](const TerrainSegment& s, double value) { return s.x1 < value; });
  if (it == segments_.end()) return segments_.size() - 1;
  return static_cast<std::size_t>(it - segments_.begin());
}

namespace {
double height_on(const TerrainSegment& s, double x) {
  if (s.x1 == s.x0) return std::max(s.z0, s.z1);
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
  for (double v : {a.x, a.y, b.x, b.y}) {
    if (!std::isfinite(v)) return std::numeric_limits<double>::quiet_NaN();
  }
  if (b.x < a.x) std::swap(a, b);
  auto line_z = [&](double x) {
    return b.x == a.x ? std::min(a.y, b.y) : a.y + (x - a.x) / (b.x - a.x) * (b.y - a.y);
  };
  // height_at for x that never decrease: the segment it would search for only moves forward, so a cursor
  // walks to it (this query runs for every sample of every swing curve tried).
  const std::size_t first = segment_index(a.x);
  std::size_t cursor = first;
  auto height = [&](double x) {
    while (cursor + 1 < segments_.size() && segments_[cursor].x1 < x) ++cursor;
    double h = height_on(segments_[cursor], x);
    if (cursor + 1 < segments_.size() && segments_[cursor + 1].x0 <= x) {
      h = std::max(h, height_on(segments_[cursor + 1], x));
    }
    return h;
  };
  double lowest = a.y - height(a.x);
  // The difference is linear between terrain vertices, so its minimum is at a vertex or an end.
  for (std::size_t i = first; i < segments_.size() && segments_[i].x0 <= b.x; ++i) {
    for (double x : {segments_[i].x0, segments_[i].x1}) {
      if (x >= a.x && x <= b.x) lowest = std::min(lowest, line_z(x) - height(x));
    }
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
