// The core's blocks on their own (no SystemC): the address generator's datapath against the
// skewed memory's layout, the shear DDA's incremental steps against its direct value, the weight
// generator's integer ROM against golden's double-precision generator, and the driver's registers
// for a case worked by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <tuple>
#include <random>
#include <set>

#include "arch_common.h"
#include "golden/kernel.h"
#include "modules/address_unit.h"
#include "modules/shear_dda.h"
#include "modules/weight_generator.h"

using namespace ppconv;
using namespace ppconv::test;
using nlohmann::json;

namespace {

// The voxel (storage x, y, z) that virtual pipeline p reads in stream cycle t, from the stream's
// definition (ARCHITECTURE.md §7), independently of the address generator's adds.
std::array<int, 3> voxel_of(const Prepared& p, const FrameProgram& prog, long t, int pv) {
  const int Np = p.cfg.Np, d = p.fz.mirror_k ? -1 : 1;
  const long ext_i = prog.get(hw::EXT_I), ext_j = prog.get(hw::EXT_J), row = prog.get(hw::ROW_CYCLES),
             slice = prog.get(hw::SLICE_CYCLES);
  const long c0 = (ext_i - prog.get(hw::ADDR_VI0)) % ext_i;
  const long k = t / slice, r = (t % slice) / row, g = t % row;
  long vi = (g * Np + pv - (r + k + c0)) % ext_i;
  if (vi < 0) vi += ext_i;
  std::array<int, 3> xyz{};
  xyz[size_t(p.fz.axis_i)] = int(d > 0 ? vi : ext_i - 1 - vi);
  xyz[size_t(p.fz.axis_j)] = int(d > 0 ? r : ext_j - 1 - r);
  xyz[size_t(p.fz.axis_k)] = int(p.fz.mirror_k ? p.fz.Nk - 1 - k : k);
  return xyz;
}

}  // namespace

// For every principal axis, both slice orders and random views, with and without the border
// slots and with non-cubic extents: every cycle's N_p reads hit N_p distinct banks, each the
// layout's word of the voxel its pipeline reads; every voxel of the streamed block is read once;
// and (bank, word) stores the volume's storage once.
TEST(SkewedMemory, EveryCyclesReadsHitDistinctBanksAndEachVoxelIsReadOnce) {
  const unsigned seed = 20261216;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> yaw(-180, 180), pitch(-80, 80);
  std::cout << "seed " << seed << "\n";
  std::vector<std::pair<double, double>> views = {{0, 0},  {180, 0},  {90, 0},    {-90, 0},   {0, 89},
                                                  {0, -89}, {30, 20}, {150, -30}, {-120, 50}};
  for (int n = 0; n < 8; ++n) views.emplace_back(yaw(rng), pitch(rng));
  std::set<std::pair<int, bool>> seen;
  for (int np : {1, 4, 8})
    for (bool border : {false, true})
      for (auto [y, pch] : views) {
        Prepared p = prepare(load_scene("builtin:sphere256", {"volume.size=[16,12,10]", "view.yaw=" + std::to_string(y),
                                                              "view.pitch=" + std::to_string(pch),
                                                              "hardware.pipelines=" + std::to_string(np)}));
        if (border)
          p.cfg = elaborate(p.volume.dims, 8, p.cfg.kernel, p.cfg.fmt, np, 8, p.source, 0,
                            std::max(p.fz.base_w, p.fz.base_h), true);
        seen.insert({p.fz.axis_k, p.fz.mirror_k});
        const FrameProgram prog = program_of(p);
        hw::RegisterFile regs(p.cfg.core);
        apply(prog, regs);
        hw::AddressUnit unit(p.cfg.core);
        unit.start_frame(regs);
        const Layout& L = p.cfg.layout;
        std::vector<uint8_t> read(size_t(L.ext[0]) * L.ext[1] * L.ext[2], 0);
        const long row = prog.get(hw::ROW_CYCLES), ext_j = prog.get(hw::EXT_J);
        long wrong = 0;
        for (long t = 0; t < prog.read_cycles(); ++t) {
          if (t % row == 0) unit.row_start();
          std::set<int> banks;
          for (int q = 0; q < np; ++q) {
            const auto xyz = voxel_of(p, prog, t, q);
            const int b = L.bank(xyz[0], xyz[1], xyz[2]);
            wrong += b != unit.bank_of_pipe(q) || unit.word(q) != L.word(xyz[0], xyz[1], xyz[2]);
            banks.insert(b);
            ++read[(size_t(xyz[2]) * L.ext[1] + size_t(xyz[1])) * L.ext[0] + size_t(xyz[0])];
          }
          unit.step();
          if ((t + 1) % row == 0) unit.end_row(((t + 1) / row) % ext_j == 0);
          ASSERT_EQ(int(banks.size()), np) << "cycle " << t << " yaw " << y << " pitch " << pch;
        }
        EXPECT_EQ(wrong, 0) << "yaw " << y << " pitch " << pch << " N_p " << np << (border ? " border" : "");
        // the streamed block: the i and j axes' whole storage extents, the volume's slices along k
        long streamed = 0, twice = 0;
        for (auto c : read) streamed += c == 1, twice += c > 1;
        EXPECT_EQ(twice, 0) << "a voxel read twice a frame";
        EXPECT_EQ(streamed, long(prog.read_cycles()) * np);
        std::set<long> where;  // the layout stores the storage block once
        for (int z = 0; z < L.ext[2]; ++z)
          for (int yy = 0; yy < L.ext[1]; ++yy)
            for (int x = 0; x < L.ext[0]; ++x) {
              ASSERT_LT(L.word(x, yy, z), L.bank_words());
              where.insert(long(L.bank(x, yy, z)) * L.bank_words() + L.word(x, yy, z));
            }
        EXPECT_EQ(long(where.size()), long(L.ext[0]) * L.ext[1] * L.ext[2]);
      }
  EXPECT_EQ(seen.size(), 6u);  // every principal axis, both slice orders
}

// The shear DDA steps its values by adds (N_p D a cycle, -d D a row, EXT_I D at a wrap, one multiply
// a slice): every slot it gives has the ray, enable and phase of the direct value T0 + slot D.
// The driver loads the banks row by row, stepping the skew index; each voxel must land where the
// layout's equations put it: bank (x + y + z) mod N_p, word floor(m_s / N_p) + y X_p/N_p +
// z X_p Y_p/N_p with m_s = (x + y + z) mod X_p, the padding 0.
TEST(SkewedMemory, LoadBanksPutsEachVoxelWhereEquations10To12Say) {
  for (const auto& [dims, Np, M, border] : std::vector<std::tuple<std::array<int, 3>, int, int, bool>>{
           {{5, 7, 3}, 4, 2, false}, {{9, 4, 6}, 2, 3, true}, {{16, 16, 16}, 8, 3, false}, {{3, 3, 3}, 1, 2, true},
           {{13, 2, 5}, 16, 4, true}}) {
    SCOPED_TRACE(std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + " N_p=" +
                 std::to_string(Np));
    Volume vol(dims[0], dims[1], dims[2], 12);
    for (size_t n = 0; n < vol.data.size(); ++n) vol.data[n] = uint16_t(1 + n % 4000);
    const Layout L = Layout::for_volume(dims, Np, M, border);
    std::vector<std::vector<uint16_t>> store(size_t(Np), std::vector<uint16_t>(size_t(L.bank_words()), 0));
    std::vector<uint16_t*> banks;
    for (auto& b : store) banks.push_back(b.data());
    load_banks(vol, L, banks);
    size_t placed = 0;
    for (int z = 0; z < dims[2]; ++z)
      for (int y = 0; y < dims[1]; ++y)
        for (int x = 0; x < dims[0]; ++x) {
          const long ms = (long(x) + y + z) % L.ext[0];
          const long word = ms / Np + long(y) * (L.ext[0] / Np) + long(z) * (long(L.ext[0]) * L.ext[1] / Np);
          ASSERT_EQ(store[size_t((x + y + z) % Np)][size_t(word)], vol.at(x, y, z)) << "voxel " << x << "," << y << "," << z;
          ++placed;
        }
    size_t nonzero = 0;
    for (const auto& b : store) nonzero += size_t(std::count_if(b.begin(), b.end(), [](uint16_t v) { return v != 0; }));
    EXPECT_EQ(nonzero, placed) << "words written outside the volume's places";
  }
}

TEST(ShearDDA, IncrementalStepsGiveTheDirectValuesRayEnableAndPhase) {
  for (const auto& sets : {std::vector<std::string>{"volume.size=32", "view.projection=perspective", "view.yaw=20",
                                                    "view.pitch=10", "kernel.name=lagrange3"},
                           std::vector<std::string>{"volume.size=[24,16,20]", "view.projection=perspective",
                                                    "view.yaw=160", "view.pitch=-15", "view.distance=3"}}) {
    const Prepared p = prepare(load_scene("builtin:sphere256", sets));
    const FrameProgram prog = program_of(p);
    hw::RegisterFile regs(p.cfg.core);
    apply(prog, regs);
    const hw::CoreParams& P = p.cfg.core;
    long checked = 0, wrong = 0;
    for (int n = 0; n < P.Np; ++n) {
      hw::ShearDda dda(P, regs, n);
      dda.start_frame();
      const long cycles = prog.get(hw::PREAMBLE) + prog.read_cycles();
      for (long c = 0; c < cycles; ++c) {
        hw::Element e;
        dda.element(&e);
        if (e.k < 0 || e.k >= p.fz.Nk) continue;
        const hw::SliceEntry& S = regs.slice(e.k);
        const hw::SlotState i = hw::resolve_slot(S.T0i + int64_t(e.si) * S.D, S.D, S.A, P.dda_frac_bits,
                                                 P.fmt.phase_bits, false);
        const int kj = regs.clamp_slice(e.k + (e.has(hw::kJnext) ? 1 : 0));
        const hw::SliceEntry& Sj = regs.slice(kj);
        const hw::SlotState j = hw::resolve_slot(Sj.T0j + int64_t(e.sj) * Sj.D, Sj.D, Sj.A, P.dda_frac_bits,
                                                 P.fmt.phase_bits, false);
        ++checked;
        wrong += e.u != i.ray || e.pi != i.phase || e.w != j.ray || e.pj != j.phase;
      }
    }
    EXPECT_GT(checked, 0);
    EXPECT_EQ(wrong, 0) << json(sets).dump();
  }
}

// Two implementations of the weights: the core's integer ROM (exact fractions) and golden's
// generator (the kernel in double, then rounded): the same integers for every phase.
TEST(WeightGenerator, TheCoresRomIsGoldensGeneratorAtEveryPhase) {
  for (int P : {4, 8, 12})
    for (int W : {8, 10, 14})
      for (auto [kind, M] : {std::pair{KernelKind::nearest, 1}, {KernelKind::lagrange2, 2}, {KernelKind::lagrange3, 3},
                             {KernelKind::box, 3}, {KernelKind::box, 4}, {KernelKind::box, 5}}) {
        Kernel k;
        k.kind = kind;
        k.width = M;
        k.M = M;
        long wrong = 0;
        for (int ph = 0; ph < (1 << P); ++ph) {
          int g[9];
          int32_t c[9];
          fixed_weights(k, ph, P, 1.0, W, g);
          if (kind == KernelKind::box) hw::WeightGenerator::box(M, W, false, c);
          else hw::WeightGenerator::lagrange(M, ph, P, W, false, c);
          for (int l = 0; l < M; ++l) wrong += g[l] != c[l];
        }
        EXPECT_EQ(wrong, 0) << to_string(kind) << " M " << M << " P " << P << " W " << W;
      }
}

// The driver's registers for a case worked by hand: an 8^3 cube, N_p = 4, lagrange3, viewed
// along +z (i = x, j = y, k = z, not mirrored), the paper's stream: X_p = Y_p = Z_p = 8.
TEST(Driver, TheRegistersOfAnEightCubeAlongZ) {
  const Prepared p = prepare(load_scene("builtin:sphere256", {"volume.size=8", "view.yaw=0", "view.pitch=0",
                                                              "kernel.name=lagrange3", "hardware.border_slots=false"}));
  ASSERT_EQ(p.fz.axis_k, 2);
  ASSERT_FALSE(p.fz.mirror_k);
  const FrameProgram f = program_of(p);
  using namespace hw;
  EXPECT_EQ(f.get(EXT_I), 8);
  EXPECT_EQ(f.get(EXT_J), 8);
  EXPECT_EQ(f.get(EXT_K), 8);
  EXPECT_EQ(f.get(ROW_CYCLES), 2);     // 8 / 4
  EXPECT_EQ(f.get(SLICE_CYCLES), 16);  // 8 * 8 / 4
  EXPECT_EQ(f.get(SLOT_LO), 0);
  EXPECT_EQ(f.get(SLOT_HI_I), 7);
  // lagrange3: below = above = 1; the k-chain of slot 0 starts on slice -1, the j-chain of its
  // row 0 one row before: global row -(8 + 1) = slice -2, row 7, rotation (7 - 2 + 0) mod 8 = 5
  EXPECT_EQ(f.get(START_K), -2);
  EXPECT_EQ(f.get(START_ROW), 7);
  EXPECT_EQ(f.get(START_ROT), 5);
  EXPECT_EQ(f.get(PREAMBLE), 9 * 2);
  // the address generator: x has no word coefficient, y 8/4 = 2, z 8*8/4 = 16
  EXPECT_EQ(f.get(SKEW_MOD), 8);
  EXPECT_EQ(f.get(ADDR_CI), 0);
  EXPECT_EQ(f.get(ADDR_ROW_BASE), 2);
  EXPECT_EQ(f.get(ADDR_SLICE_BASE), -2 * 7 + 16);
  EXPECT_EQ(f.get(ADDR_JUMP), 2);      // (2 - 8) mod 8
  EXPECT_EQ(f.get(ADDR_SLICE_MS), 0);  // (2 - 8 - 2) mod 8
  EXPECT_EQ(f.get(ADDR_VI0), 0);
  EXPECT_EQ(f.get(ADDR_MS0), 0);
  EXPECT_EQ(f.get(ADDR_BASE0), 0);
  EXPECT_EQ(f.get(WEIGHT_MODE), WEIGHT_LAGRANGE);
  EXPECT_EQ(f.get(K_PHASE), 1 << 7);  // odd M: the cell centre, P = 8
}
