#pragma once
// Shared by the two encoders of the scene tree (writer_x3d.cpp: XML, writer_vrml.cpp: classic VRML); not
// part of the public API. Both write numbers with the same digits and lists with the same separators; only
// the delimiters around lists, booleans and strings differ.

#include <optional>
#include <ostream>
#include <string>

#include "stride/result.hpp"
#include "stride/x3d/scene.hpp"
#include "stride/x3d/scene_tree.hpp"

namespace stride::x3d::detail {

// A numeric value's text without delimiters: "x y z" for a vector, "x y z a" for a rotation; lists joined by
// ", " (vectors, rotations, colours) or " " (numbers, indices). Booleans and strings have none (empty).
std::string number_text(const tree::Value& value);
void append_number_text(std::string& out, const tree::Value& value);
// format_number's text appended to `out`.
void append_number(std::string& out, double value, int decimals);
// True for the MF types (lists).
bool is_list(const tree::Value& value);
// A string in double quotes with '"' and '\' escaped; control characters dropped.
std::string quoted(const std::string& text);

// A generous guess at a scene file's size (for reserving its text once): about 64 bytes a key.
std::size_t expected_bytes(const Scene& scene);
// The whole X3D document (nothing on a libxml2 failure) and the whole VRML97 file, for write_scene to write
// in one piece with no copy between.
std::optional<std::string> x3d_text(const Scene& scene);
std::string vrml_text(const Scene& scene);

Error write_error(std::string message);
// Writes `text` to `out`; an Error when the stream fails.
stride::Status put(std::ostream& out, const std::string& text);

}  // namespace stride::x3d::detail
