// ppconv — a frame to render, as every model level takes it: the volume, the transfer function,
// the view and its factorisation, and the configuration elaborated from them. The front end
// (frontend/render.h) makes one from a scene.
#pragma once
#include <string>

#include "golden/options.h"
#include "golden/transfer.h"
#include "golden/view.h"
#include "golden/volume.h"
#include "levels/config.h"

namespace ppconv {

struct Prepared {
  std::string source;       // the scene file or builtin:NAME (errors and reports name it)
  std::string description;  // the scene's one line
  Volume volume;
  TransferFunction transfer;
  ViewSpec view;
  RenderOptions render;     // the golden renderers' options
  Factorization fz;
  Config cfg;
};

// The frame's register writes for a core built with `params` (the host's driver), with a fault of
// the catalogue; a driver refusal is an InputError naming the scene and its field.
FrameProgram program_scene(const Prepared& p, const hw::CoreParams& params, hw::Fault fault = hw::FAULT_NONE);

}  // namespace ppconv
