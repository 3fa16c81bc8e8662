#include "stride/x3d/export.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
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
  if (auto status = validate(static_cast<const SceneOptions&>(options)); !status) return status;
  return validate(static_cast<const PageOptions&>(options));
}

stride::Status write_scene(std::ostream& out, const stride::Terrain& terrain, const stride::Motion& motion,
                           Format format, const ExportOptions& options, ExportStats* stats) {
  if (auto status = validate(options); !status) return status;
  auto scene = build_scene(terrain, motion, options);
  if (!scene) return scene.error();
  // Count what goes out (for the statistics) while writing it.
  std::ostringstream text;
  stride::Status status = Ok{};
  switch (format) {
    case Format::x3d:
      status = write_x3d(text, *scene);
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
    for (const RotationTrack& track : scene->timelines.rotations) {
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
  ExportOptions named = options;
  if (named.file_name.empty()) named.file_name = std::filesystem::path(path).filename().string();
  if (auto status = write_scene(text, terrain, motion, format, named, stats); !status) {
    Error error = status.error();
    error.message = path + ": " + error.message;
    return error;
  }
  return files::write_file_atomically(path, text.str());
}

}  // namespace stride::x3d
