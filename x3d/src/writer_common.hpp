#pragma once
// Shared by the two encoders of the scene tree (writer_x3d.cpp: XML, writer_vrml.cpp: classic VRML); not
// part of the public API. Both write numbers with the same digits and lists with the same separators; only
// the delimiters around lists, booleans and strings differ.

#include <ostream>
#include <string>

#include "stride/result.hpp"
#include "stride/x3d/scene_tree.hpp"

namespace stride::x3d::detail {

// A numeric value's text without delimiters: "x y z" for a vector, "x y z a" for a rotation; lists joined by
// ", " (vectors, rotations, colours) or " " (numbers, indices). Booleans and strings have none (empty).
std::string number_text(const tree::Value& value);
// True for the MF types (lists).
bool is_list(const tree::Value& value);
// A string in double quotes with '"' and '\' escaped; control characters dropped.
std::string quoted(const std::string& text);

Error write_error(std::string message);
// Writes `text` to `out`; an Error when the stream fails.
stride::Status put(std::ostream& out, const std::string& text);

}  // namespace stride::x3d::detail
