#include "stride/x3d/export.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace stride::x3d {

namespace {
Error invalid(std::string message, std::string field = {}) {
  return Error{ErrorKind::invalid_argument, std::move(message), std::move(field), std::nan(""), -1};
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
  (void)out;
  (void)terrain;
  (void)motion;
  (void)format;
  (void)stats;
  if (auto status = validate(options); !status) return status;
  return invalid("the exporter is not written yet");
}

stride::Status write_scene_file(const std::string& path, const stride::Terrain& terrain,
                                const stride::Motion& motion, Format format, const ExportOptions& options,
                                ExportStats* stats) {
  if (path.empty()) return invalid("output path is empty", "path");
  const std::string temporary = path + ".tmp-stride";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) return invalid("cannot create '" + temporary + "' to write " + path, "path");
    auto status = write_scene(file, terrain, motion, format, options, stats);
    if (status) {
      file.flush();
      if (!file) status = invalid("cannot write '" + path + "'", "path");
    }
    file.close();
    if (status && file.fail()) status = invalid("cannot write '" + path + "'", "path");
    if (!status) {
      std::remove(temporary.c_str());
      Error error = status.error();
      error.message = path + ": " + error.message;
      return error;
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    return invalid("cannot rename '" + temporary + "' to '" + path + "'", "path");
  }
  return Ok{};
}

}  // namespace stride::x3d
