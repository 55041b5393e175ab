// ppconv — scenes (README "Scene keys"): the TOML keys, their defaults, loading and --set overrides.
#pragma once
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "golden/format.h"
#include "golden/kernel.h"
#include "golden/options.h"
#include "golden/transfer.h"
#include "golden/view.h"
#include "golden/volume.h"

namespace ppconv {

struct VolumeSpec {
  std::string source = "builtin";  // raw | den | builtin
  std::string path;                // resolved against the scene file's folder
  std::array<int, 3> dims{0, 0, 0};
  std::string type = "uint8";      // uint8 | uint16 (raw)
  std::string name = "sphere";     // builtin phantom
  std::array<int, 3> size{64, 64, 64};
  int period = 16;
};

struct HardwareSpec {
  int pipelines = 4;            // N_p
  double memory_cycle_ns = 8;   // T_m
  int V = 0;                    // cube side; 0 = largest side padded to a multiple of N_p
  bool border_slots = true;     // serve every slot whose taps touch the volume (else the paper's)
  bool border_slots_given = false;  // the scene sets it (else a side of 1024 falls back to the paper's)
};

// The render.* keys: the level `render` uses when --level is not given, and the golden renderers'
// options (golden/options.h).
struct RenderSpec : RenderOptions {
  std::string level = "golden-float";
};

struct Scene {
  std::string file;         // where it came from: a path or builtin:NAME (used in errors)
  std::string dir;          // folder relative paths resolve against
  std::string description;  // one line
  VolumeSpec volume;
  TransferFunction transfer;
  ViewSpec view;
  Kernel kernel;            // kernel.M is elaborated later (needs the view)
  HardwareSpec hardware;
  Formats format;
  RenderSpec render;
};

// SCENE is a path to a TOML file or builtin:NAME. overrides are "section.key=value" with a TOML
// value (strings may be bare). Throws InputError naming the file and field.
Scene load_scene(const std::string& scene, const std::vector<std::string>& overrides = {});
Scene parse_scene_toml(const std::string& text, const std::string& file, const std::string& dir,
                       const std::vector<std::string>& overrides = {});
// A scene given as JSON of the TOML's shape (report.json's "resolved_scene"): objects are tables,
// integers stay integers; the same keys, checks and overrides as a TOML file.
Scene parse_scene_json(const nlohmann::json& j, const std::string& file, const std::string& dir,
                       const std::vector<std::string>& overrides = {});
Volume load_scene_volume(const Scene& s);

// format.preset: sets the format keys of the named preset (README "Fixed-point error analysis");
// false for an unknown name.
bool apply_format_preset(const std::string& name, Formats* f);
const std::vector<std::string>& format_preset_names();

// A built-in scene: one of the TOML files in testbench/frontend/scenes/ (name = the file's stem).
struct BuiltinScene {
  const char* name;
  const char* toml;
};
const std::vector<BuiltinScene>& builtin_scenes();
// Its `description` key.
std::string builtin_description(const BuiltinScene& b);

}  // namespace ppconv
