// ppconv — which verilated configuration of the Verilog core serves a scene (modules/rtl): the
// same N_p, M, voxel width and formats, sides and base plane no larger than it was built for,
// and the scene's register settings within what it offers (no per-slice weight tables, no border
// slots, the table mode only in the table configuration). The scene then runs on that
// configuration's elaboration parameters, at every level the run uses (the cross-check's formats
// follow V_max: the DDA's fraction bits).
#pragma once
#include <string>
#include <vector>

#include "levels/job.h"
#include "modules/core_params.h"
#include "modules/rtl/rtl_configs.h"

namespace ppconv {

struct RtlChoice {
  const hw::RtlConfig* config = nullptr;
  hw::CoreParams params;  // derived from the configuration's request
};

// Throws InputError naming the scene and the field that rules each built configuration out, with
// the list of the built ones and how to build another.
RtlChoice select_rtl_config(const std::vector<const Prepared*>& frames, int base_max, bool table_mode);

// The request a configuration was derived from.
hw::CoreRequest rtl_request(const hw::RtlConfig& c);

// One line per built configuration (ppconv rtl-configs, the errors).
std::string rtl_config_list();

}  // namespace ppconv
