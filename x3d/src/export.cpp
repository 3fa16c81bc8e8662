#include "stride/x3d/export.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "stride/files/files.hpp"
#include "stride/x3d/scene.hpp"
#include "stride/x3d/writers.hpp"

namespace stride::x3d {

namespace {
Error invalid(std::string message, std::string field = {}) {
  return Error::invalid_argument(std::move(field), std::move(message));
}
bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

const char* to_string(Format format) {
  switch (format) {
    case Format::x3d:
      return "x3d";
    case Format::vrml:
      return "vrml";
    case Format::x3dom_html:
      return "x3dom-html";
    case Format::xite_html:
      return "xite-html";
  }
  return "?";
}

std::optional<Format> format_from_path(const std::string& path) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ends_with(lower, ".x3d")) return Format::x3d;
  if (ends_with(lower, ".wrl")) return Format::vrml;
  if (ends_with(lower, ".xite.html")) return Format::xite_html;
  if (ends_with(lower, ".html")) return Format::x3dom_html;
  return std::nullopt;
}

stride::Status validate(const ExportOptions& options) {
  if (options.x3d_version != "3.3" && options.x3d_version != "4.0") {
    return invalid("X3D version must be 3.3 or 4.0, not '" + options.x3d_version + "'", "x3d_version");
  }
  if (!std::isfinite(options.joint_tolerance) || options.joint_tolerance <= 0 ||
      options.joint_tolerance > 10) {
    return invalid("joint tolerance must be in (0, 10] degrees", "joint_tolerance");
  }
  if (!std::isfinite(options.foot_tolerance) || options.foot_tolerance <= 0 || options.foot_tolerance > 0.1) {
    return invalid("foot tolerance must be in (0, 0.1] m", "foot_tolerance");
  }
  if (!std::isfinite(options.terrain_width) || options.terrain_width <= 0 || options.terrain_width > 100) {
    return invalid("terrain width must be in (0, 100] m", "terrain_width");
  }
  for (char c : options.title) {
    if (static_cast<unsigned char>(c) < 0x20) return invalid("title has a control character", "title");
  }
  const std::pair<const char*, const std::string*> addresses[] = {{"x3dom_script", &options.x3dom_script},
                                                                  {"x3dom_css", &options.x3dom_css},
                                                                  {"x_ite_script", &options.x_ite_script}};
  for (const auto& [name, value] : addresses) {
    if (value->find_first_of("\"'<>") != std::string::npos ||
        std::any_of(value->begin(), value->end(),
                    [](char c) { return static_cast<unsigned char>(c) < 0x20; })) {
      return invalid(std::string(name) + " has a quote, '<', '>' or a control character", name);
    }
  }
  return Ok{};
}

stride::Status write_scene(std::ostream& out, const stride::Terrain& terrain, const stride::Motion& motion,
                           Format format, const ExportOptions& options, ExportStats* stats) {
  auto scene = build_scene(terrain, motion, options);
  if (!scene) return scene.error();
  // Count what goes out (for the statistics) while writing it.
  std::ostringstream text;
  stride::Status status = Ok{};
  switch (format) {
    case Format::x3d:
      status = write_x3d(text, *scene, options.x3d_version);
      break;
    case Format::vrml:
      status = write_vrml(text, *scene);
      break;
    case Format::x3dom_html:
      status = write_x3dom_page(text, *scene, options);
      break;
    case Format::xite_html:
      status = write_xite_page(text, *scene, options);
      break;
  }
  if (!status) return status;
  const std::string bytes = text.str();
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) return invalid("the output stream failed");
  if (stats) {
    stats->bytes = bytes.size();
    stats->frames = scene->timelines.frames;
    stats->keys_per_interpolator.clear();
    stats->keys_per_interpolator.emplace_back("humanoid_root_translation", scene->timelines.root.key.size());
    for (const AngleTrack& track : scene->timelines.rotations) {
      stats->keys_per_interpolator.emplace_back(scene->humanoid.joint(track.joint).name + "_rotation",
                                                track.key.size());
    }
  }
  return Ok{};
}

stride::Status write_scene_file(const std::string& path, const stride::Terrain& terrain,
                                const stride::Motion& motion, Format format, const ExportOptions& options,
                                ExportStats* stats) {
  if (path.empty()) return invalid("output path is empty", "path");
  // The whole scene first, then one atomic write (stride::files): a failure leaves nothing at `path`.
  std::ostringstream text;
  if (auto status = write_scene(text, terrain, motion, format, options, stats); !status) {
    Error error = status.error();
    error.message = path + ": " + error.message;
    return error;
  }
  return files::write_file_atomically(path, text.str());
}

}  // namespace stride::x3d
