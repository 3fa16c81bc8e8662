// What the XML and classic encoders share (writer_common.hpp).
#include "writer_common.hpp"

#include <cmath>

#include "stride/x3d/writers.hpp"

namespace stride::x3d::detail {

namespace {

// `count` items, each written by `item(i)`, joined by `separator`.
template <typename Item>
std::string joined(std::size_t count, const char* separator, Item item) {
  std::string s;
  for (std::size_t i = 0; i < count; ++i) {
    if (i) s += separator;
    s += item(i);
  }
  return s;
}

std::string vec(glm::dvec3 v, int decimals) {
  return format_number(v.x, decimals) + " " + format_number(v.y, decimals) + " " +
         format_number(v.z, decimals);
}

std::string rotation(const tree::Rotation& r) { return vec(r.axis, 6) + " " + format_number(r.angle, 6); }

struct NumberText {
  std::string operator()(bool) const { return {}; }
  std::string operator()(const std::string&) const { return {}; }
  std::string operator()(const tree::Strings&) const { return {}; }
  std::string operator()(const tree::Number& n) const { return format_number(n.value, n.decimals); }
  std::string operator()(const tree::Vec3& v) const { return vec(v.value, v.decimals); }
  std::string operator()(const tree::Rotation& r) const { return rotation(r); }
  std::string operator()(const tree::Colour& c) const { return vec(c.rgb, 3); }
  std::string operator()(const tree::Numbers& n) const {
    return joined(n.values.size(), " ",
                  [&](std::size_t i) { return format_number(n.values[i], n.decimals); });
  }
  std::string operator()(const tree::Int32s& n) const {
    return joined(n.values.size(), " ", [&](std::size_t i) { return std::to_string(n.values[i]); });
  }
  std::string operator()(const tree::Vec3s& v) const {
    return joined(v.values.size(), ", ", [&](std::size_t i) { return vec(v.values[i], v.decimals); });
  }
  std::string operator()(const tree::Rotations& r) const {
    return joined(r.values.size(), ", ", [&](std::size_t i) { return rotation(r.values[i]); });
  }
  std::string operator()(const tree::Colours& c) const {
    return joined(c.values.size(), ", ", [&](std::size_t i) { return vec(c.values[i], 3); });
  }
};

}  // namespace

std::string number_text(const tree::Value& value) { return std::visit(NumberText{}, value); }

bool is_list(const tree::Value& value) {
  return std::holds_alternative<tree::Strings>(value) || std::holds_alternative<tree::Numbers>(value) ||
         std::holds_alternative<tree::Int32s>(value) || std::holds_alternative<tree::Vec3s>(value) ||
         std::holds_alternative<tree::Rotations>(value) || std::holds_alternative<tree::Colours>(value);
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out + "\"";
}

Error write_error(std::string message) { return Error::invalid_argument("", std::move(message)); }

stride::Status put(std::ostream& out, const std::string& text) {
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) return Error::io("", "the output stream failed");
  return Ok{};
}

}  // namespace stride::x3d::detail
