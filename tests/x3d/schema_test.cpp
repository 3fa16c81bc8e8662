// Every X3D document the exporter writes validates against the X3D schemas and DTDs in ../shared/x3d-schema
// (3.3 and 4.0): the XSD checks structure, field types and enumerations; the DTD checks that every ROUTE and
// USE names an existing DEF. Also checks the H-Anim rules the schemas cannot: the root joint is the skeleton,
// every joint, segment and site is listed again by USE.
#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/valid.h>
#include <libxml/xmlschemas.h>
#include <libxml/xmlversion.h>

#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "stride/x3d/export.hpp"
#include "test_walks.hpp"
#include "xml_support.hpp"

namespace stride::x3d {
namespace {

using testing::shared_dir;

// libxml2 2.12 made the structured error const.
#if LIBXML_VERSION >= 21200
using ErrorArgument = const xmlError*;
#else
using ErrorArgument = xmlError*;
#endif
void collect(void* context, ErrorArgument error) {
  auto* messages = static_cast<std::string*>(context);
  // The DTD's "Content model ... is not determinist" notes are harmless (x3d-schema/README.md).
  if (error && error->level >= XML_ERR_ERROR &&
      !(error->message && std::string(error->message).find("not determinist") != std::string::npos)) {
    *messages += std::to_string(error->line) + ": " + (error->message ? error->message : "?");
  }
}
// libxml2's generic (printf-style) error callback; the DTD parser's "not determinist" notes come this way
// too.
void ignore_generic(void*, const char*, ...) {}

struct Schemas {
  xmlSchemaPtr schema = nullptr;
  xmlDtdPtr dtd = nullptr;
  ~Schemas() {
    if (schema) xmlSchemaFree(schema);
    if (dtd) xmlFreeDtd(dtd);
  }
};

std::unique_ptr<Schemas> load(const std::string& version, std::string& why) {
  const auto dir = shared_dir() / "x3d-schema";
  const auto xsd = dir / ("x3d-" + version + ".xsd");
  const auto dtd = dir / ("x3d-" + version + ".dtd");
  if (!std::filesystem::exists(xsd) || !std::filesystem::exists(dtd)) {
    why = "no X3D " + version + " schema in " + dir.string();
    return nullptr;
  }
  auto s = std::make_unique<Schemas>();
  xmlSetGenericErrorFunc(nullptr, ignore_generic);
  xmlSchemaParserCtxtPtr parser = xmlSchemaNewParserCtxt(xsd.c_str());
  s->schema = xmlSchemaParse(parser);
  xmlSchemaFreeParserCtxt(parser);
  s->dtd = xmlParseDTD(nullptr, reinterpret_cast<const xmlChar*>(dtd.c_str()));
  if (!s->schema || !s->dtd) {
    why = "cannot parse " + xsd.string() + " or " + dtd.string();
    return nullptr;
  }
  return s;
}

using Doc = std::unique_ptr<xmlDoc, decltype(&xmlFreeDoc)>;

Doc parse(const std::string& text) {
  return Doc(xmlReadMemory(text.data(), static_cast<int>(text.size()), "scene.x3d", nullptr, XML_PARSE_NONET),
             xmlFreeDoc);
}

std::string xsd_errors(Schemas& s, xmlDocPtr doc) {
  std::string messages;
  xmlSchemaValidCtxtPtr ctxt = xmlSchemaNewValidCtxt(s.schema);
  xmlSchemaSetValidStructuredErrors(ctxt, collect, &messages);
  const int rc = xmlSchemaValidateDoc(ctxt, doc);
  xmlSchemaFreeValidCtxt(ctxt);
  if (rc != 0 && messages.empty()) messages = "xmlSchemaValidateDoc returned " + std::to_string(rc);
  return messages;
}

std::string dtd_errors(Schemas& s, xmlDocPtr doc) {
  std::string messages;
  xmlValidCtxtPtr ctxt = xmlNewValidCtxt();
  xmlSetStructuredErrorFunc(&messages, collect);
  const int ok = xmlValidateDtd(ctxt, doc, s.dtd);
  xmlSetStructuredErrorFunc(nullptr, nullptr);
  xmlFreeValidCtxt(ctxt);
  if (!ok && messages.empty()) messages = "xmlValidateDtd failed";
  return messages;
}

using testing::attribute;

void walk_tree(xmlNodePtr node, const std::function<void(xmlNodePtr)>& visit) {
  for (xmlNodePtr n = node; n; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    visit(n);
    walk_tree(n->children, visit);
  }
}

// H-Anim rules the schemas do not check.
// `joints`: how many joints the version's skeleton has (3.3: 18; 4.0: 55 with HAnim 2.0's hierarchy).
void expect_hanim_lists(xmlDocPtr doc, std::size_t joints) {
  xmlNodePtr humanoid = nullptr;
  walk_tree(xmlDocGetRootElement(doc), [&](xmlNodePtr n) {
    if (xmlStrEqual(n->name, reinterpret_cast<const xmlChar*>("HAnimHumanoid"))) humanoid = n;
  });
  ASSERT_NE(humanoid, nullptr);
  std::map<std::string, std::set<std::string>> defined, listed;  // element name -> DEFs / USEs
  int skeleton_roots = 0;
  std::map<std::string, int> skin_fields;
  for (xmlNodePtr n = humanoid->children; n; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    const std::string field = attribute(n, "containerField");
    if (field == "skinCoord" || field == "skinNormal" || field == "skin") {
      ++skin_fields[field];
    } else if (field == "skeleton") {
      ++skeleton_roots;
      EXPECT_EQ(attribute(n, "name"), "humanoid_root");
      walk_tree(n, [&](xmlNodePtr d) {
        const std::string def = attribute(d, "DEF");
        if (!def.empty()) defined[reinterpret_cast<const char*>(d->name)].insert(def);
      });
    } else {
      const std::string use = attribute(n, "USE");
      EXPECT_FALSE(use.empty()) << "humanoid child without USE";
      listed[reinterpret_cast<const char*>(n->name)].insert(use);
      const std::string want = xmlStrEqual(n->name, reinterpret_cast<const xmlChar*>("HAnimJoint")) ? "joints"
                               : xmlStrEqual(n->name, reinterpret_cast<const xmlChar*>("HAnimSegment"))
                                   ? "segments"
                                   : "sites";
      EXPECT_EQ(field, want) << use;
    }
  }
  EXPECT_EQ(skeleton_roots, 1);
  // A skin is all three fields once (the mesh, its coordinates and their normals), or none of them.
  if (!skin_fields.empty()) {
    EXPECT_EQ(skin_fields, (std::map<std::string, int>{{"skin", 1}, {"skinCoord", 1}, {"skinNormal", 1}}));
  }
  for (const char* kind : {"HAnimJoint", "HAnimSegment", "HAnimSite"}) {
    EXPECT_EQ(defined[kind], listed[kind]) << kind;
    EXPECT_FALSE(defined[kind].empty()) << kind;
  }
  EXPECT_EQ(defined["HAnimJoint"].size(), joints);
  EXPECT_EQ(defined["HAnimSite"].size(), 4u);
}

struct Case {
  std::string walk;
  std::string version;
  bool reduce, extras, loop;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.walk << " " << c.version << (c.reduce ? " reduced" : " full") << (c.extras ? " markers" : "")
      << (c.loop ? " loop" : " once");
}

class SchemaTest : public ::testing::TestWithParam<Case> {};

TEST_P(SchemaTest, ValidatesAgainstXsdAndDtd) {
  const Case& c = GetParam();
  std::string why;
  auto schemas = load(c.version, why);
  if (!schemas) GTEST_SKIP() << why;
  STRIDE_MAKE_WALK(w, c.walk);
  ExportOptions options;
  options.x3d_version = *x3d_version_from_string(c.version);
  options.reduce_keys = c.reduce;
  options.markers = options.pelvis_path = c.extras;
  options.loop = c.loop;
  std::ostringstream out;
  ASSERT_TRUE(write_scene(out, w.terrain, w.motion, Format::x3d, options).ok());
  Doc doc = parse(out.str());
  ASSERT_TRUE(doc) << "not well-formed XML";
  EXPECT_EQ(xsd_errors(*schemas, doc.get()), "");
  EXPECT_EQ(dtd_errors(*schemas, doc.get()), "");
  expect_hanim_lists(doc.get(), c.version == "4.0" ? 55u : 18u);
}

INSTANTIATE_TEST_SUITE_P(Walks, SchemaTest,
                         ::testing::Values(Case{"flat", "3.3", true, false, true},
                                           Case{"flat", "4.0", true, false, true},
                                           Case{"stairs_up", "3.3", true, true, true},
                                           Case{"stairs_up", "4.0", false, true, false},
                                           Case{"stairs_down", "3.3", false, false, false},
                                           Case{"stairs_down", "4.0", true, true, true}),
                         [](const auto& test) {
                           const Case& c = test.param;
                           std::string v = c.version == "3.3" ? "v33" : "v40";
                           return c.walk + "_" + v + (c.reduce ? "_reduced" : "_full") +
                                  (c.extras ? "_markers" : "") + (c.loop ? "" : "_once");
                         });

// A document with a dangling ROUTE must fail the DTD check (the check is not vacuous).
TEST(SchemaCheck, DtdCatchesDanglingRoute) {
  std::string why;
  auto schemas = load("3.3", why);
  if (!schemas) GTEST_SKIP() << why;
  const testing::Walk w = testing::flat_walk(2);
  std::ostringstream out;
  ASSERT_TRUE(write_scene(out, w.terrain, w.motion, Format::x3d, {}).ok());
  std::string text = out.str();
  const auto at = text.find("toNode=\"hanim_l_knee\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 21, "toNode=\"hanim_l_kneX\"");
  Doc doc = parse(text);
  ASSERT_TRUE(doc);
  EXPECT_NE(dtd_errors(*schemas, doc.get()), "");
}

}  // namespace
}  // namespace stride::x3d
