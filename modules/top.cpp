#include "modules/top.h"

#include "golden/error.h"

namespace ppconv::arch {

static void check_taps(const Prepared& p) {
  if (p.cfg.M > kMaxLateral)
    throw InputError(p.source, p.cfg.kernel.kind == KernelKind::box ? "kernel.width" : "kernel.name",
                     "M = " + std::to_string(p.cfg.M) + " exceeds the cycle level's " + std::to_string(kMaxLateral) + " taps");
}

Top::Top(sc_core::sc_module_name name, const Prepared& p, TableMode table, const std::string& mutation)
    : sc_module(name),
      clk("clk", sc_core::sc_time(p.cfg.memory_cycle_ns, sc_core::SC_NS)),
      geo((check_taps(p), make_geometry(p.cfg, p.fz))),
      shear((geo.mutation = mutation, std::make_unique<ShearDDA>(geo, p.cfg, p.fz))),
      address_generator(std::make_unique<AddressGenerator>("address_generator", geo)),
      core(std::make_unique<ComputeCore>("core", geo, *shear, p.cfg.fmt, table)),
      compositor(std::make_unique<Compositor>("compositor", geo, p.cfg.fmt, p.transfer, p.fz.base_w, p.fz.base_h,
                                              !table.on)),
      pipe(core->pipe),
      deskew(core->deskew) {
  const int Np = geo.Np;
  bank.init(Np, [&](const char* n, size_t i) { return new MemoryBank(n, int(i), geo); });
  req.init(Np, [](const char* n, size_t) { return new sc_core::sc_signal<int64_t>(n, -1); });  // -1: no read
  voxel.init(Np);
  lane_slot.init(Np);
  lane_sample.init(Np);
  address_generator->clk(clk);
  address_generator->frame_start(frame_start);
  core->clk(clk);
  core->frame_start(frame_start);
  compositor->clk(clk);
  for (int n = 0; n < Np; ++n) {
    const size_t i = size_t(n);
    address_generator->req[i](req[i]);
    bank[i].clk(clk);
    bank[i].req(req[i]);
    bank[i].data(voxel[i]);
    core->voxel[i](voxel[i]);
    core->lane_slot[i](lane_slot[i]);
    core->lane_sample[i](lane_sample[i]);
    compositor->lane_slot[i](lane_slot[i]);
    compositor->lane_sample[i](lane_sample[i]);
  }
  std::vector<MemoryBank*> banks;
  for (auto& b : bank) banks.push_back(&b);
  MemoryBank::load(banks, geo, p.volume);
}

nlohmann::json Top::resources() const {
  const Formats fm = pipe[0].formats();
  uint64_t mults = 0, adders = 0, delay_bits = 0, delay_lines = 0, words = 0;
  for (const auto& pp : pipe) {
    for (int a = 0; a < 3; ++a) {
      const ConvolutionGroup& g = pp.group(Axis(a));
      // element widths: voxels into the i group, stage registers after it
      const int in_bits = a == kI ? fm.voxel_bits : fm.stage_bits();
      const int sum_bits = fm.stage_bits() + fm.weight_frac_bits + 2;
      mults += uint64_t(geo.M);
      adders += uint64_t(geo.M);
      delay_bits += uint64_t(geo.A) * in_bits;  // the own element's folding delays
      for (int s = 0; s < geo.M; ++s) {
        if (s >= 1) {
          delay_bits += g.stage(s).left_folding_delay().bits(in_bits) + uint64_t(2 * geo.A) * in_bits;
          ++delay_lines;
        }
        if (s + 1 < geo.M) {
          delay_bits += g.stage_delay(s).bits(sum_bits);
          delay_lines += g.stage_delay(s).length() > 0;
        }
      }
    }
  }
  for (const auto& b : bank) words += b.words_count();
  return {{"source", "elaborated modules"}, {"multipliers", mults}, {"adders", adders},
          {"delay_line_bits", delay_bits}, {"delay_lines", delay_lines}, {"bank_words", words},
          {"banks", geo.Np}, {"bank_word_bits", fm.voxel_bits}, {"pipelines", geo.Np}};
}

long Top::frame_cycles_bound() const {
  // request -> bank data (1) -> pipeline (latency) -> sample register -> deskew (1) -> compositor (1)
  return geo.preamble_cycles() + long(geo.read_cycles()) + 2 + pipe[0].latency() + 4;
}

}  // namespace ppconv::arch
