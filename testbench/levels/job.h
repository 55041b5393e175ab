// ppconv — a frame to render, as every model level takes it: the volume, the transfer function,
// the view and its factorisation, and the configuration elaborated from them. The front end
// (frontend/render.h) makes one from a scene.
#pragma once
#include <string>
#include <vector>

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
  Factorization fz;  // the view's factorisation: its first part when it has several
  // The view's parts (golden/view.h factorize_view): one (fz), or one per principal axis and
  // direction its rays have, each rendered as a frame of its own and warped and merged.
  std::vector<Factorization> parts;
  Config cfg;

  bool multi_part() const { return parts.size() > 1; }
};

// One frame per part of the view: `p` itself (its fz is the first part) and, for each other part,
// a copy of `p` with that part as its fz and without the voxels (volume.dims and bits only): the
// frames share p's volume, which the banks hold once.
struct PartFrames {
  std::vector<Prepared> rest;
  std::vector<const Prepared*> frames;
};
PartFrames part_frames(const Prepared& p);

// The frame's register writes for a core built with `params` (the host's driver), with a fault of
// the catalogue; a driver refusal is an InputError naming the scene and its field.
// window_first, window_last: a window of slices (FrameSpec::window_first).
FrameProgram program_scene(const Prepared& p, const hw::CoreParams& params, hw::Fault fault = hw::FAULT_NONE,
                           int window_first = -1, int window_last = -1);

}  // namespace ppconv
