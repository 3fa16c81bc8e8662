#pragma once
// Writers: encode a Scene (scene.hpp) as a file. Each builds the scene tree (scene_tree.hpp) and encodes it
// to a std::ostream, failing only when the stream or libxml2 does; export.hpp's write_scene_file() wraps
// them with a temporary file and a rename.
//
// Names in every format: joints, segments and sites are DEF'd "hanim_" + their H-Anim name; the clock is
// "walk_clock"; interpolators are "<joint name>_rotation" and "humanoid_root_translation".
//
//   write_x3d          the tree in the XML encoding through libxml2's xmlTextWriter. 3.3: profile Immersive
//                      + component H-Anim level 1, DOCTYPE and schema of X3D 3.3, HAnimHumanoid version 2.0,
//                      ISO 19774 names. 4.0: profile Immersive + component HAnim level 1, HAnim 2.0 names
//                      (loa left at its default: view3dscene 4.2 rejects it). The skeleton's root joint has
//                      containerField "skeleton"; every joint, segment and site is listed again by USE in
//                      the humanoid's joints, segments and sites.
//   write_vrml         tree::for_vrml97 of the tree in the classic encoding: VRML97 with the H-Anim 1.1
//                      Humanoid, Joint, Segment and Site PROTOs declared in the file (the skeleton goes in
//                      humanoidBody), with the names of the scene's version.
//   write_x3dom_page   an HTML page for X3DOM: tree::for_x3dom of the tree inline in XML (the skeleton as
//                      named Transforms: X3DOM's core build has no HAnim nodes), every element with an
//                      explicit closing tag.
//   write_xite_page    an HTML page for X_ITE: an <x3d-canvas> and the X3D document (HAnim nodes) in a
//                      <script type="model/x3d+xml"> block, loaded with Browser.createX3DFromString.
// When the TimeSensor does not loop, a large ProximitySensor starts it when the page or file is opened.

#include <memory>
#include <ostream>
#include <string>

#include "stride/result.hpp"
#include "stride/x3d/scene.hpp"
#include "stride/x3d/web_runtime.hpp"

namespace stride::x3d {

// The HTML pages' player (web_runtime.hpp): from a CDN (the pinned jsDelivr addresses, with integrity), from
// a folder beside the page, or inside the page.
struct PageOptions {
  // cdn only: other addresses for the scripts and style sheet (written without integrity); empty: the pinned
  // ones.
  std::string x3dom_script, x3dom_css, x_ite_script;
  WebRuntime web_runtime = WebRuntime::cdn;
  // local and embed: the player's files (read_web_runtime; X3DOM's for .html, X_ITE's for .xite.html).
  // write_scene_file writes them beside a local page.
  std::shared_ptr<const WebRuntimeFiles> runtime_files;
};
// Rules: no address contains a quote, '<', '>' or a control character.
stride::Status validate(const PageOptions& options);

// The X3D version is the scene's (Scene::x3d_version).
stride::Status write_x3d(std::ostream& out, const Scene& scene);
stride::Status write_vrml(std::ostream& out, const Scene& scene);
stride::Status write_x3dom_page(std::ostream& out, const Scene& scene, const PageOptions& options);
stride::Status write_xite_page(std::ostream& out, const Scene& scene, const PageOptions& options);

// "0.25", "-1.5", "0": fixed `decimals`, trailing zeros dropped, never "-0".
std::string format_number(double value, int decimals);

}  // namespace stride::x3d
