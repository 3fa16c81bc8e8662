// The scene tree (scene_tree.hpp): what build_document puts in it and what the VRML97 and X3DOM
// transformations change, checked on the tree itself rather than on the text.
#include "stride/x3d/scene_tree.hpp"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "stride/x3d/writers.hpp"
#include "test_walks.hpp"

namespace stride::x3d::tree {
namespace {

Scene flat_scene(X3dVersion version, Figure figure = Figure::automatic) {
  const testing::Walk w = testing::flat_walk(2);
  SceneOptions options;
  options.x3d_version = version;
  options.figure = figure;
  options.markers = true;
  return build_scene(w.terrain, w.motion, options).value();
}

// Every node's type and every DEF name in the document.
std::multiset<std::string> types(const Document& doc) {
  std::multiset<std::string> out;
  for (const Node& n : doc.nodes) visit(n, [&](const Node& node) { out.insert(node.type); });
  return out;
}
std::set<std::string> defs(const Document& doc) {
  std::set<std::string> out;
  for (const Node& n : doc.nodes) {
    visit(n, [&](const Node& node) {
      if (!node.def.empty()) out.insert(node.def);
    });
  }
  return out;
}

const Node& humanoid(const Document& doc, const std::string& type) {
  for (const Node& n : doc.nodes) {
    if (n.type == type) return n;
  }
  throw std::runtime_error("no " + type);
}

TEST(SceneTree, HumanoidListsEveryJointSegmentAndSiteByUse) {
  const Scene scene = flat_scene(X3dVersion::v4_0);
  const Document doc = build_document(scene);
  EXPECT_EQ(doc.component, "HAnim");
  const Node& h = humanoid(doc, "HAnimHumanoid");
  ASSERT_NE(h.child_field("skeleton"), nullptr);
  ASSERT_EQ(h.child_field("skeleton")->nodes.size(), 1u);
  EXPECT_EQ(h.child_field("skeleton")->nodes[0].def, "hanim_humanoid_root");
  ASSERT_NE(h.child_field("joints"), nullptr);
  EXPECT_EQ(h.child_field("joints")->nodes.size(), scene.humanoid.joints.size());
  const std::set<std::string> named = defs(doc);
  for (const char* list : {"joints", "segments", "sites"}) {
    for (const Node& ref : h.child_field(list)->nodes) {
      EXPECT_FALSE(ref.use.empty());
      EXPECT_TRUE(named.count(ref.use)) << ref.use << " in " << list << " names no DEF";
    }
  }
  EXPECT_EQ(types(doc).count("HAnimJoint"), scene.humanoid.joints.size() * 2);  // skeleton + USE list
  EXPECT_EQ(build_document(flat_scene(X3dVersion::v3_3)).component, "H-Anim");
}

TEST(SceneTree, X3domVariantHasNoHAnimNodeAndKeepsEveryName) {
  // The X3DOM page's figure: the rigid segments (its core draws no skin).
  const Document x3d = build_document(flat_scene(X3dVersion::v3_3, Figure::segments));
  const Document page = for_x3dom(x3d);
  for (const std::string& type : types(page)) EXPECT_EQ(type.rfind("HAnim", 0), std::string::npos) << type;
  // The USE lists go with the HAnimHumanoid; every DEF stays, so the ROUTEs still find their joints.
  EXPECT_EQ(defs(page), defs(x3d));
  EXPECT_EQ(page.routes.size(), x3d.routes.size());
  bool found_root = false;
  for (const Node& n : page.nodes) {
    if (n.def != "hanim_stride") continue;
    EXPECT_EQ(n.type, "Group");
    ASSERT_EQ(n.children.size(), 1u);
    EXPECT_EQ(n.children[0].name, "children");
    EXPECT_EQ(n.children[0].nodes[0].type, "Transform");
    EXPECT_EQ(n.children[0].nodes[0].field("name"), nullptr);
    found_root = true;
  }
  EXPECT_TRUE(found_root);
  // Lit as the other players light it: X3DOM's gamma decoding of colours is off (its default washes the scene
  // out; tools/render-browsers.sh shows the three players side by side).
  ASSERT_FALSE(page.nodes.empty());
  EXPECT_EQ(page.nodes.front().type, "Environment");
  ASSERT_NE(page.nodes.front().field("gammaCorrectionDefault"), nullptr);
  EXPECT_EQ(std::get<std::string>(page.nodes.front().field("gammaCorrectionDefault")->value), "none");
  for (const Node& n : x3d.nodes) EXPECT_NE(n.type, "Environment") << "X3DOM's node only in the X3DOM page";
}

TEST(SceneTree, Vrml97VariantUsesTheHAnim11Protos) {
  const Document doc = for_vrml97(build_document(flat_scene(X3dVersion::v3_3)));
  EXPECT_TRUE(doc.hanim_1_1_protos);
  const Node& h = humanoid(doc, "Humanoid");
  EXPECT_NE(h.child_field("humanoidBody"), nullptr);
  EXPECT_EQ(h.child_field("skeleton"), nullptr);
  EXPECT_EQ(std::get<std::string>(h.field("version")->value), "1.1");
  const auto all = types(doc);
  EXPECT_EQ(all.count("HAnimJoint"), 0u);
  EXPECT_GT(all.count("Joint"), 0u);
  EXPECT_GT(all.count("Site"), 0u);
}

// Both encoders write the same numbers: every interpolator key list of the X3D file appears in the VRML97
// file's text.
TEST(SceneTree, BothEncodingsWriteTheSameKeys) {
  const Scene scene = flat_scene(X3dVersion::v3_3);
  std::ostringstream x3d, vrml;
  ASSERT_TRUE(write_x3d(x3d, scene).ok());
  ASSERT_TRUE(write_vrml(vrml, scene).ok());
  for (const Node& n : build_document(scene).nodes) {
    if (n.type != "OrientationInterpolator") continue;
    std::string keys;
    for (double k : std::get<Numbers>(n.field("key")->value).values) keys += format_number(k, 8) + " ";
    keys.pop_back();
    EXPECT_NE(x3d.str().find("key=\"" + keys + "\""), std::string::npos) << n.def;
    EXPECT_NE(vrml.str().find("key [ " + keys + " ]"), std::string::npos) << n.def;
  }
}

}  // namespace
}  // namespace stride::x3d::tree
