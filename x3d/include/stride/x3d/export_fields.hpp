#pragma once
// The exporter's options as a field table (stride/fields.hpp): one row per field of SceneOptions (scene.hpp)
// and PageOptions (writers.hpp), the two parts of ExportOptions, naming its unit, range and doc. The stride
// command's scene options take their choices, defaults and help from here; validate(SceneOptions) enforces
// the same ranges (a test checks each row against it). World files carry none of these but the terrain
// width (<terrain width>, stride::World::width), which the command copies into terrain_width_m.

#include "stride/fields.hpp"
#include "stride/x3d/export.hpp"

namespace stride::x3d {

inline constexpr const char* x3d_version_names[] = {"3.3", "4.0"};  // X3dVersion's values, in order

inline constexpr Field<SceneOptions> scene_option_fields[] = {
    {.name = "x3d_version",
     .attribute = "x3d",
     .member = member<&SceneOptions::x3d_version>,
     .kind = FieldKind::choice,
     .doc = "X3D version: 3.3 (ISO 19774 joint names, l_ankle) or 4.0 (HAnim 2.0 names)",
     .choices = x3d_version_names},
    {.name = "figure",
     .attribute = "figure",
     .member = member<&SceneOptions::figure>,
     .kind = FieldKind::choice,
     .doc = "the humanoid's figure: auto (skin in X3D and the X_ITE page, segments in VRML97 and the "
            "X3DOM page, whose H-Anim cannot skin), skin (one mesh the joints bend), segments (rigid "
            "rounded pieces) or skeleton (bones and joints)",
     .choices = figure_names},
    {.name = "reduce_keys",
     .attribute = "reduceKeys",
     .member = member<&SceneOptions::reduce_keys>,
     .kind = FieldKind::flag,
     .doc = "drop the keys a browser's interpolation reproduces within the tolerances"},
    {.name = "joint_tolerance_deg",
     .attribute = "jointTolerance",
     .member = member<&SceneOptions::joint_tolerance_deg>,
     .unit = Unit::degree,
     .min = open_bound(0),
     .max = closed_bound(10),
     .doc = "key reduction: the most a joint angle may differ from the walk's"},
    {.name = "foot_tolerance_m",
     .attribute = "footTolerance",
     .member = member<&SceneOptions::foot_tolerance_m>,
     .unit = Unit::metre,
     .min = open_bound(0),
     .max = closed_bound(0.1),
     .doc = "key reduction: the most ankle, heel and toe may be from the walk's"},
    {.name = "markers",
     .attribute = "markers",
     .member = member<&SceneOptions::markers>,
     .kind = FieldKind::flag,
     .doc = "a disc at each foothold"},
    {.name = "pelvis_path",
     .attribute = "pelvisPath",
     .member = member<&SceneOptions::pelvis_path>,
     .kind = FieldKind::flag,
     .doc = "the pelvis path as a line"},
    {.name = "loop",
     .attribute = "loop",
     .member = member<&SceneOptions::loop>,
     .kind = FieldKind::flag,
     .doc = "play the walk over and over"},
    {.name = "terrain_width_m",
     .attribute = "width",
     .member = member<&SceneOptions::terrain_width_m>,
     .unit = Unit::metre,
     .min = open_bound(0),
     .max = closed_bound(100),
     .doc = "the terrain's extent across the walk"},
    {.name = "title",
     .attribute = "title",
     .member = member<&SceneOptions::title>,
     .kind = FieldKind::text,
     .doc = "the scene's title (no control characters)"},
    {.name = "file_name",
     .attribute = "fileName",
     .member = member<&SceneOptions::file_name>,
     .kind = FieldKind::text,
     .doc = "the file's name for the X3D title meta (default: the output's name)"},
    {.name = "url",
     .attribute = "url",
     .member = member<&SceneOptions::url>,
     .kind = FieldKind::text,
     .doc = "the address the scene is published at (X3D identifier meta; ending in '/': a folder)"},
};

inline constexpr const char* web_runtime_names[] = {"cdn", "local",
                                                    "embed"};  // WebRuntime's values, in order

inline constexpr Field<PageOptions> page_option_fields[] = {
    {.name = "web_runtime",
     .attribute = "webRuntime",
     .member = member<&PageOptions::web_runtime>,
     .kind = FieldKind::choice,
     .doc =
         "the HTML page's X3D player: cdn (pinned jsDelivr addresses with integrity), local (copied into a "
         "folder beside the page) or embed (inside the page: plays from file:// with no network)",
     .choices = web_runtime_names},
    {.name = "x3dom_script",
     .attribute = "x3domScript",
     .member = member<&PageOptions::x3dom_script>,
     .kind = FieldKind::text,
     .doc = "address of x3dom.js for the X3DOM page (no quote, '<', '>')"},
    {.name = "x3dom_css",
     .attribute = "x3domCss",
     .member = member<&PageOptions::x3dom_css>,
     .kind = FieldKind::text,
     .doc = "address of x3dom.css for the X3DOM page"},
    {.name = "x_ite_script",
     .attribute = "xIteScript",
     .member = member<&PageOptions::x_ite_script>,
     .kind = FieldKind::text,
     .doc = "address of x_ite.js for the X_ITE page"},
};

}  // namespace stride::x3d
