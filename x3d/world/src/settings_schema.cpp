// The world schema's settings types (<body>, <planner> with its <weights>, <motion>), made from the field
// tables (stride/fields.hpp): one xs:attribute per row, its type from the row's kind, its documentation
// from the row's doc, unit, range and default.

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

#include "stride/fields.hpp"
#include "stride/world/world.hpp"

namespace stride {

namespace {

const char* const begin_marker =
    "  <!-- Generated from the field tables (lib/include/stride/fields.hpp) by tools/embed-world-schema.sh:"
    " edit the tables, not this part. -->\n";
const char* const end_marker = "  <!-- End of the generated part. -->\n";

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else if (c == '&') {
      out += "&amp;";
    } else {
      out += c;
    }
  }
  return out;
}

std::string documentation(const std::string& text) {
  return "<xs:annotation><xs:documentation>" + escaped(text) + "</xs:documentation></xs:annotation>";
}

// "hip to knee; m, in [0.1, 2], default 0.425" (file units).
template <class S>
std::string row_documentation(const Field<S>& row) {
  const S defaults{};
  std::string text = row.doc;
  if (row.kind == FieldKind::number || row.kind == FieldKind::integer) text += "; " + range_doc(row);
  const double value = row.member.get ? row.member.get(defaults) : 0;
  if (row.kind == FieldKind::choice) {
    text += std::string("; default ") + choice_name(row, value);
  } else if (row.kind == FieldKind::flag) {
    text += std::string("; default ") + (value != 0 ? "true" : "false");
  } else if ((row.kind == FieldKind::integer || row.kind == FieldKind::number) && row.zero_name &&
             value == 0) {
    text += std::string("; default ") + row.zero_name;
  } else if (row.kind == FieldKind::integer) {
    text += ", default " + std::to_string(static_cast<long long>(value));
  } else if (row.kind != FieldKind::text) {
    text += ", default " + message_number(to_file_units(row.unit, value));
  }
  return text;
}

// An xs:integer restricted to the row's range (from 1 when 0 has a name), indented by `indent`.
template <class S>
std::string whole_number_type(const Field<S>& row, const std::string& indent) {
  const auto facet = [&](const char* name, double value) {
    return std::isfinite(value) ? indent + "    <xs:" + name + " value=\"" + message_number(value) + "\"/>\n"
                                : std::string();
  };
  const Range range = file_range(row);
  return indent + "<xs:simpleType>\n" + indent + "  <xs:restriction base=\"xs:integer\">\n" +
         facet("minInclusive", range.min.value) + facet("maxInclusive", range.max.value) + indent +
         "  </xs:restriction>\n" + indent + "</xs:simpleType>\n";
}

// The xs:attribute of a row, indented by `indent`.
template <class S>
std::string attribute(const Field<S>& row, const std::string& indent) {
  const std::string head = indent + "<xs:attribute name=\"" + row.attribute + "\"";
  const std::string doc = documentation(row_documentation(row));
  if (row.kind == FieldKind::number && !row.zero_name)
    return head + " type=\"number\">" + doc + "</xs:attribute>\n";
  if (row.kind == FieldKind::flag) return head + " type=\"xs:boolean\">" + doc + "</xs:attribute>\n";
  if (row.kind == FieldKind::text) return head + " type=\"xs:string\">" + doc + "</xs:attribute>\n";
  const std::string in = indent + "  ";
  std::string type;
  if (row.kind == FieldKind::choice) {
    type = in + "<xs:simpleType>\n" + in + "  <xs:restriction base=\"xs:string\">\n";
    for (const char* name : row.choices) type += in + "    <xs:enumeration value=\"" + name + "\"/>\n";
    type += in + "  </xs:restriction>\n" + in + "</xs:simpleType>\n";
  } else if (row.kind == FieldKind::number) {  // a number or the word for 0
    type = in + "<xs:simpleType>\n" + in + "  <xs:union memberTypes=\"number\">\n" + in +
           "    <xs:simpleType><xs:restriction base=\"xs:string\"><xs:enumeration value=\"" + row.zero_name +
           "\"/></xs:restriction></xs:simpleType>\n" + in + "  </xs:union>\n" + in + "</xs:simpleType>\n";
  } else if (row.zero_name) {
    type = in + "<xs:simpleType>\n" + in + "  <xs:union>\n" + whole_number_type(row, in + "    ") + in +
           "    <xs:simpleType><xs:restriction base=\"xs:string\"><xs:enumeration value=\"" + row.zero_name +
           "\"/></xs:restriction></xs:simpleType>\n" + in + "  </xs:union>\n" + in + "</xs:simpleType>\n";
  } else {
    type = whole_number_type(row, in);
  }
  return head + ">\n" + in + doc + "\n" + type + indent + "</xs:attribute>\n";
}

template <class S>
std::string attributes(std::span<const Field<S>> table, const std::string& indent) {
  std::string out;
  for (const Field<S>& row : table) out += attribute(row, indent);
  return out;
}

std::string settings_types() {
  std::string out = begin_marker;
  out +=
      "  <xs:complexType name=\"body\">\n    " +
      documentation("The walker (stride::Body, body_fields). An absent attribute keeps the engine default.") +
      "\n" + attributes<Body>(body_fields, "    ") + "  </xs:complexType>\n\n";
  out += "  <xs:complexType name=\"planner\">\n    " +
         documentation("The footstep planner (stride::PlannerSettings, planner_fields).") + "\n" +
         "    <xs:sequence>\n      <xs:element name=\"weights\" minOccurs=\"0\">\n        " +
         documentation("Cost weights of Search::optimal (stride::CostWeights, cost_weight_fields).") + "\n" +
         "        <xs:complexType>\n" + attributes<CostWeights>(cost_weight_fields, "          ") +
         "        </xs:complexType>\n      </xs:element>\n    </xs:sequence>\n" +
         attributes<PlannerSettings>(planner_fields, "    ") + "  </xs:complexType>\n\n";
  out += "  <xs:complexType name=\"motion\">\n    " +
         documentation("The walk's options (stride::WalkOptions, walk_fields).") + "\n" +
         attributes<WalkOptions>(walk_fields, "    ") + "  </xs:complexType>\n";
  return out + end_marker;
}

}  // namespace

std::string with_generated_settings_schema(const std::string& xsd) {
  const std::size_t begin = xsd.find(begin_marker);
  const std::size_t end = xsd.find(end_marker);
  if (begin == std::string::npos || end == std::string::npos || end < begin) return xsd;
  return xsd.substr(0, begin) + settings_types() + xsd.substr(end + std::string(end_marker).size());
}

}  // namespace stride
