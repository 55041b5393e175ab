#include "modules/top.h"

#include "golden/error.h"

namespace ppconv::arch {

Top::Top(sc_core::sc_module_name name, const Prepared& p, TableMode table, const std::string& mutation)
    : sc_module(name), clk("clk", sc_core::sc_time(p.cfg.memory_cycle_ns, sc_core::SC_NS)), geo(make_geometry(p.cfg, p.fz)) {
  geo.mutation = mutation;
  const int Np = geo.Np;
  if (geo.M > kMaxLateral)
    throw InputError(p.scene.file, "kernel.name",
                     "M = " + std::to_string(geo.M) + " exceeds the cycle level's " + std::to_string(kMaxLateral) + " taps");
  shear = std::make_unique<ShearDDA>(geo, p.cfg, p.fz);
  address_generator = std::make_unique<AddressGenerator>("address_generator", geo);
  bank.init(Np, [&](const char* n, size_t i) { return new MemoryBank(n, int(i), geo); });
  pipe.init(Np, [&](const char* n, size_t i) {
    return new ConvolutionPipeline(n, int(i), geo, *shear, p.cfg.fmt, table);
  });
  deskew = std::make_unique<Deskew>("deskew", geo);
  compositor = std::make_unique<Compositor>("compositor", geo, p.cfg.fmt, p.scene.transfer, p.fz.base_w, p.fz.base_h, !table.on);
  req.init(Np);
  voxel.init(Np);
  lateral.init(Np);
  sample.init(Np);
  lane.init(Np);

  address_generator->clk(clk);
  deskew->clk(clk);
  compositor->clk(clk);
  for (int n = 0; n < Np; ++n) {
    address_generator->req[size_t(n)](req[size_t(n)]);
    bank[size_t(n)].clk(clk);
    bank[size_t(n)].req(req[size_t(n)]);
    bank[size_t(n)].data(voxel[size_t(n)]);
    auto& pp = pipe[size_t(n)];
    pp.clk(clk);
    pp.voxel(voxel[size_t(n)]);
    const int right = (n + 1) % Np, left = (n + Np - 1) % Np;  // a ring: neighbours only
    pp.from_right(lateral[size_t(right)]);
    pp.from_left(lateral[size_t(left)]);
    ring_.emplace_back(right, left);
    pp.lateral(lateral[size_t(n)]);
    pp.sample(sample[size_t(n)]);
    deskew->in[size_t(n)](sample[size_t(n)]);
    deskew->out[size_t(n)](lane[size_t(n)]);
    compositor->lane[size_t(n)](lane[size_t(n)]);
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
