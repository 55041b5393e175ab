// libFuzzer: a scene. The input is TOML text, then NUL-separated --set overrides. Bad input must
// be an InputError (nothing else may escape), and a scene that parses must come back unchanged
// through report.json's resolved scene (JSON) and through its TOML text.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "frontend/report_meta.h"
#include "fuzz/nul_split.h"
#include "frontend/scene.h"
#include "golden/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<std::string> parts =
      ppconv::fuzz::split_blob(std::string(reinterpret_cast<const char*>(data), size));
  const std::string text = parts.front();
  const std::vector<std::string> sets(parts.begin() + 1, parts.end());
  ppconv::Scene s;
  try {
    s = ppconv::parse_scene_toml(text, "fuzz.toml", "/nonexistent", sets);
  } catch (const ppconv::InputError&) {
    return 0;
  }
  const nlohmann::json j = ppconv::scene_to_json(s);
  try {
    if (ppconv::scene_to_json(ppconv::parse_scene_json(nlohmann::json::parse(j.dump()), "r.json", "/nonexistent")) != j)
      std::abort();  // the report's resolved scene would not rerun this scene
    if (ppconv::scene_to_json(ppconv::parse_scene_toml(ppconv::scene_to_toml(s), "r.toml", "/nonexistent")) != j)
      std::abort();  // scenes --show --resolved would not give this scene back
  } catch (const ppconv::InputError&) {
    std::abort();  // a scene that parsed must parse again
  }
  return 0;
}
