// The exporter's field table (stride/x3d/export_fields.hpp) against validate(SceneOptions): each row's
// range is the one validate() enforces (a value just inside each end accepted, just outside refused, naming
// the row's field), its choices are X3dVersion's names, and every row reaches a distinct member.
#include "stride/x3d/export_fields.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

namespace stride::x3d {
namespace {

TEST(ExportFields, RangesAreTheOnesValidateEnforces) {
  ASSERT_TRUE(validate(SceneOptions{}).ok());
  for (const auto& row : scene_option_fields) {
    if (row.kind != FieldKind::number) continue;
    ASSERT_TRUE(std::isfinite(row.min.value) && std::isfinite(row.max.value)) << row.name;
    const auto accepted = [&](double value) {
      SceneOptions options;
      row.member.set(options, value);
      const Status status = validate(options);
      if (!status.ok()) {
        EXPECT_EQ(status.error().field, row.name) << status.error().message;
      }
      return status.ok();
    };
    const double step = 1e-9;
    EXPECT_EQ(accepted(row.min.closed ? row.min.value : row.min.value + step), true) << row.name;
    EXPECT_EQ(accepted(row.min.closed ? row.min.value - step : row.min.value), false) << row.name;
    EXPECT_EQ(accepted(row.max.closed ? row.max.value : row.max.value - step), true) << row.name;
    EXPECT_EQ(accepted(row.max.closed ? row.max.value + step : row.max.value), false) << row.name;
    EXPECT_FALSE(accepted(std::nan(""))) << row.name;
  }
}

TEST(ExportFields, ChoicesAreTheVersionNames) {
  const auto& version = *find_field<SceneOptions>(scene_option_fields, "x3d_version");
  for (X3dVersion v : {X3dVersion::v3_3, X3dVersion::v4_0}) {
    SceneOptions options;
    options.x3d_version = v;
    EXPECT_STREQ(choice_name(version, version.member.get(options)), to_string(v));
    EXPECT_EQ(x3d_version_from_string(choice_name(version, version.member.get(options))), v);
  }
}

TEST(ExportFields, EveryRowReachesItsOwnMember) {
  std::set<std::string> names, attributes;
  for (const auto& row : scene_option_fields) {
    EXPECT_TRUE(names.insert(row.name).second) << row.name;
    EXPECT_TRUE(attributes.insert(row.attribute).second) << row.attribute;
    EXPECT_FALSE(std::string(row.doc).empty()) << row.name;
    SceneOptions options;
    if (row.kind == FieldKind::text) {
      row.member.set_text(options, "changed");
      EXPECT_EQ(row.member.text(options), "changed");
    } else {
      row.member.set(options, row.member.get(options) == 0 ? 1 : 0);
    }
    // Exactly this row's member changed.
    for (const auto& other : scene_option_fields) {
      const SceneOptions defaults;
      const bool same = other.kind == FieldKind::text
                            ? other.member.text(options) == other.member.text(defaults)
                            : other.member.get(options) == other.member.get(defaults);
      EXPECT_EQ(same, &other != &row) << row.name << " changed " << other.name;
    }
  }
  for (const auto& row : page_option_fields) {
    PageOptions options;
    if (row.kind == FieldKind::choice) {  // web_runtime: each choice reaches the member
      for (std::size_t i = 0; i < row.choices.size(); ++i) {
        row.member.set(options, static_cast<double>(i));
        EXPECT_EQ(row.member.get(options), static_cast<double>(i)) << row.name;
        EXPECT_STREQ(row.choices[i], to_string(options.web_runtime));
      }
      continue;
    }
    row.member.set_text(options, "https://example.org/a.js");
    EXPECT_EQ(row.member.text(options), "https://example.org/a.js") << row.name;
    EXPECT_TRUE(validate(options).ok()) << row.name;
    row.member.set_text(options, "a\"b");
    EXPECT_FALSE(validate(options).ok()) << row.name;
  }
}

}  // namespace
}  // namespace stride::x3d
