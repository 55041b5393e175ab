// The built-in scenes (`ppconv scenes`). Each is an ordinary scene file, as TOML text.
#include "scene/scene.h"

namespace ppconv {

const std::vector<BuiltinScene>& builtin_scenes() {
  static const std::vector<BuiltinScene> scenes = {
      {"demo", "default demo: 128^3 engine block, perspective, lagrange3, N_p = 4", R"(
[volume]
source = "builtin"
name = "engine"
size = [128, 128, 128]
[transfer]
opacity = [[0, 0.0], [40, 0.0], [60, 0.06], [85, 0.0], [110, 0.004], [135, 0.0], [160, 0.2], [200, 0.05], [240, 0.6], [255, 0.6]]
color = [[0, [0.2, 0.4, 1.0]], [60, [0.2, 0.4, 1.0]], [110, [0.6, 0.6, 0.6]], [160, [0.3, 1.0, 0.4]], [200, [1.0, 0.55, 0.2]], [240, [1.0, 1.0, 0.9]], [255, [1.0, 1.0, 0.9]]]
[view]
projection = "perspective"
yaw = 25
pitch = 15
distance = 2.5
image = [256, 256]
[kernel]
name = "lagrange3"
[hardware]
pipelines = 4
)"},
      {"fig11a", "Fig. 11(a): opaque 64^3 cube, perspective, 2x2x2 Lagrange", R"(
[volume]
source = "builtin"
name = "cube"
size = [64, 64, 64]
[transfer]
opacity = [[0, 0.0], [255, 1.0]]
color = [[0, [1.0, 1.0, 1.0]], [255, [0.9, 0.8, 0.6]]]
[view]
projection = "perspective"
yaw = 25
pitch = 20
distance = 3.0
image = [256, 256]
[kernel]
name = "lagrange2"
)"},
      {"fig11b", "Fig. 11(b): opaque 128^3 checkerboard (64 cycles), perspective, nearest: aliasing", R"(
[volume]
source = "builtin"
name = "checker"
size = [128, 128, 128]
period = 2
[transfer]
opacity = [[0, 0.0], [255, 1.0]]
color = [[0, [1.0, 1.0, 1.0]]]
[view]
projection = "perspective"
yaw = 20
pitch = 15
distance = 2.5
image = [256, 256]
[kernel]
name = "nearest"
)"},
      {"fig11c", "Fig. 11(c): as (b) with the 3x3x3 box kernel: antialiasing", R"(
[volume]
source = "builtin"
name = "checker"
size = [128, 128, 128]
period = 2
[transfer]
opacity = [[0, 0.0], [255, 1.0]]
color = [[0, [1.0, 1.0, 1.0]]]
[view]
projection = "perspective"
yaw = 20
pitch = 15
distance = 2.5
image = [256, 256]
[kernel]
name = "box"
width = 3
)"},
      {"fig11d", "Fig. 11(d): 256^3 engine block, perspective, 3x3x3 Lagrange", R"(
[volume]
source = "builtin"
name = "engine"
size = [256, 256, 256]
[transfer]
opacity = [[0, 0.0], [40, 0.0], [60, 0.06], [85, 0.0], [110, 0.004], [135, 0.0], [160, 0.2], [200, 0.05], [240, 0.6], [255, 0.6]]
color = [[0, [0.2, 0.4, 1.0]], [60, [0.2, 0.4, 1.0]], [110, [0.6, 0.6, 0.6]], [160, [0.3, 1.0, 0.4]], [200, [1.0, 0.55, 0.2]], [240, [1.0, 1.0, 0.9]], [255, [1.0, 1.0, 0.9]]]
[view]
projection = "perspective"
yaw = 25
pitch = 15
distance = 2.5
image = [256, 256]
[kernel]
name = "lagrange3"
)"},
      {"fig11e", "Fig. 11(e): as (d), parallel projection", R"(
[volume]
source = "builtin"
name = "engine"
size = [256, 256, 256]
[transfer]
opacity = [[0, 0.0], [40, 0.0], [60, 0.06], [85, 0.0], [110, 0.004], [135, 0.0], [160, 0.2], [200, 0.05], [240, 0.6], [255, 0.6]]
color = [[0, [0.2, 0.4, 1.0]], [60, [0.2, 0.4, 1.0]], [110, [0.6, 0.6, 0.6]], [160, [0.3, 1.0, 0.4]], [200, [1.0, 0.55, 0.2]], [240, [1.0, 1.0, 0.9]], [255, [1.0, 1.0, 0.9]]]
[view]
projection = "parallel"
yaw = 25
pitch = 15
image = [256, 256]
[kernel]
name = "lagrange3"
)"},
      {"fig11f", "Fig. 11(f): the view of (d) by the ray caster on a mip-mapped volume", R"(
[volume]
source = "builtin"
name = "engine"
size = [256, 256, 256]
[transfer]
opacity = [[0, 0.0], [40, 0.0], [60, 0.06], [85, 0.0], [110, 0.004], [135, 0.0], [160, 0.2], [200, 0.05], [240, 0.6], [255, 0.6]]
color = [[0, [0.2, 0.4, 1.0]], [60, [0.2, 0.4, 1.0]], [110, [0.6, 0.6, 0.6]], [160, [0.3, 1.0, 0.4]], [200, [1.0, 0.55, 0.2]], [240, [1.0, 1.0, 0.9]], [255, [1.0, 1.0, 0.9]]]
[view]
projection = "perspective"
yaw = 25
pitch = 15
distance = 2.5
image = [256, 256]
[kernel]
name = "lagrange3"
[render]
level = "raycast"
raycast_mipmap = true
)"},
      {"brainsmall", "VolPack's brainsmall MRI head (128x128x84, libvolpack1-dev), parallel", R"(
[volume]
source = "den"
path = "/usr/share/doc/libvolpack1-dev/examples/brainsmall.den"
[transfer]
opacity = [[0, 0.0], [30, 0.0], [90, 0.3], [255, 1.0]]
color = [[0, [1.0, 1.0, 1.0]]]
[view]
projection = "parallel"
yaw = 30
pitch = 20
image = [256, 256]
[kernel]
name = "lagrange2"
)"},
      {"sphere256", "benchmark: 256^3 sphere with a radial ramp, yaw 30, parallel, lagrange2", R"(
[volume]
source = "builtin"
name = "sphere"
size = [256, 256, 256]
[transfer]
opacity = [[0, 0.0], [255, 0.08]]
color = [[0, [0.3, 0.4, 1.0]], [255, [1.0, 0.7, 0.3]]]
[view]
projection = "parallel"
yaw = 30
pitch = 0
image = [256, 256]
[kernel]
name = "lagrange2"
)"},
      {"transparent-deep", "extreme: near-transparent 16x16x1024 column over 1024 slices, lagrange3", R"(
[volume]
source = "builtin"
name = "cube"
size = [1024, 16, 16]
[transfer]
opacity = [[0, 0.001], [255, 0.002]]
color = [[0, [1.0, 1.0, 1.0]]]
[view]
projection = "parallel"
yaw = 89
pitch = 0
image = [64, 64]
[kernel]
name = "lagrange3"
)"},
      {"opaque", "extreme: fully opaque 64^3 block (every voxel alpha = 1)", R"(
[volume]
source = "builtin"
name = "cube"
size = [64, 64, 64]
[transfer]
opacity = [[0, 1.0], [255, 1.0]]
color = [[0, [0.2, 0.2, 0.2]], [255, [1.0, 1.0, 1.0]]]
[view]
projection = "parallel"
yaw = 20
pitch = 10
image = [128, 128]
[kernel]
name = "lagrange3"
)"},
      {"grazing", "extreme: grazing view, shear near 1 (yaw 44.9), 64^3 sphere", R"(
[volume]
source = "builtin"
name = "sphere"
size = [64, 64, 64]
[transfer]
opacity = [[0, 0.0], [255, 0.3]]
[view]
projection = "parallel"
yaw = 44.9
pitch = 44.0
image = [128, 128]
[kernel]
name = "lagrange2"
)"},
      {"extreme-perspective", "extreme: eye close to a 64^3 engine, aa-box with large M", R"(
[volume]
source = "builtin"
name = "engine"
size = [64, 64, 64]
[transfer]
opacity = [[0, 0.0], [50, 0.0], [120, 0.2], [255, 1.0]]
color = [[0, [0.2, 0.3, 0.8]], [255, [1.0, 0.9, 0.8]]]
[view]
projection = "perspective"
yaw = 0
pitch = 0
distance = 1.0
image = [128, 128]
[kernel]
name = "aa-box"
)"},
      {"saturated", "extreme: saturated checkerboard with the overshooting lagrange3 kernel", R"(
[volume]
source = "builtin"
name = "checker"
size = [64, 64, 64]
period = 4
[transfer]
opacity = [[0, 0.0], [255, 0.5]]
[view]
projection = "parallel"
yaw = 17
pitch = 11
image = [128, 128]
[kernel]
name = "lagrange3"
)"},
  };
  return scenes;
}

}  // namespace ppconv
