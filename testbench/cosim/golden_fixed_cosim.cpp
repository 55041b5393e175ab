#include <array>
#include <sstream>
#include <stdexcept>

#include "cosim/cosim.h"
#include "golden/composite.h"
#include "golden/shearwarp.h"

namespace ppconv {
namespace {

class GoldenFixedCosim : public Cosim {
 public:
  explicit GoldenFixedCosim(const CosimFrame& f)
      : fz_(*f.fz), ref_(f.fmt, *f.transfer, f.fz->base_w, f.fz->base_h) {
    // the slots golden-fixed serves: [lo, N + hi) along i and j, [0, N_k) along k
    const int M = f.kernel.M, off = f.kernel.first_tap_offset();
    np_ = f.Np;
    lo_ = f.border ? -(M - 1 + off) : 0;
    ni_ = fz_.Ni - lo_ + (f.border ? -off : 0);
    nj_ = fz_.Nj - lo_ + (f.border ? -off : 0);
    s_.assign(size_t(ni_) * size_t(nj_) * size_t(fz_.Nk), kNone);
    uw_.assign(s_.size(), 0);
    struct Sink : FixedSampleSink {
      GoldenFixedCosim* c;
      void sample(int i, int j, int k, int u, int w, int s) override {
        const size_t at = c->at(i, j, k);
        c->s_[at] = s;
        c->uw_[at] = (uint32_t(w) << 16) | uint32_t(u);
      }
    } sink;
    sink.c = this;
    if (f.window_first >= 0) {
      // a window of slices: golden-fixed's samples of the window, composited onto the base plane
      // the core starts from
      if (!f.start) throw std::logic_error("make_golden_fixed_cosim: a window of slices needs its start");
      ref_ = *f.start;
      FixedCompositor g = *f.start;
      FixedSlices win;
      win.first = f.window_first;
      win.last = f.window_last;
      win.onto = &g;
      golden_samples_ = shearwarp_fixed(*f.volume, fz_, f.kernel, f.fmt, *f.transfer, &sink, f.border, win).samples;
      golden_ = g.image();
    } else {
      const auto g = shearwarp_fixed(*f.volume, fz_, f.kernel, f.fmt, *f.transfer, &sink, f.border);
      golden_samples_ = g.samples;
      golden_ = g.baseplane;
    }
    lanes_.resize(64);
  }

  bool step_sample(const ObservedSample& s, long cycle) override {
    ++checked_samples_;
    const bool inside = s.i >= lo_ && s.j >= lo_ && s.k >= 0 && s.i < lo_ + ni_ && s.j < lo_ + nj_ && s.k < fz_.Nk;
    const size_t at = inside ? this->at(s.i, s.j, s.k) : 0;
    const int32_t want = inside ? s_[at] : kNone;
    const uint32_t want_uw = inside ? uw_[at] : 0;
    const int lane = s.i & (np_ - 1);  // (N_p is a power of two)
    if (s.lane != lane) {
      std::ostringstream os;
      os << "rendering pipeline " << s.lane << " sample (i,j,k)=(" << s.i << "," << s.j << "," << s.k << ") cycle " << cycle
         << ": the deskew routed it to rendering pipeline " << s.lane << ", expected " << lane << " (i mod N_p)";
      return fail(os.str());
    }
    if (want < 0 || int64_t(want) != s.s || want_uw != ((uint32_t(s.w) << 16) | uint32_t(s.u))) {
      std::ostringstream os;
      os << "rendering pipeline " << s.lane << " sample (i,j,k)=(" << s.i << "," << s.j << "," << s.k << ") cycle " << cycle
         << ": expected ";
      if (want == kSeen) os << "no second sample (already seen)";
      else if (want < 0) os << "no sample";
      else os << "0x" << std::hex << want << std::dec << " ray (" << (want_uw & 0xffff) << "," << (want_uw >> 16) << ")";
      os << ", got 0x" << std::hex << s.s << std::dec << " ray (" << s.u << "," << s.w << ")";
      return fail(os.str());
    }
    s_[at] = kSeen;
    if (!lanes_.at(size_t(s.lane)).push(s)) return fail("rendering pipeline " + std::to_string(s.lane) +
                                                        ": more samples in flight than its pipeline holds");
    return true;
  }

  bool step_write(const ObservedWrite& w, long cycle) override {
    ++checked_writes_;
    auto& q = lanes_.at(size_t(w.lane));
    if (q.empty()) {
      std::ostringstream os;
      os << "rendering pipeline " << w.lane << " cycle " << cycle << ": a base-plane write at " << w.addr
         << " with no sample before it";
      return fail(os.str());
    }
    const ObservedSample s = q.pop();
    const uint32_t addr = uint32_t(s.w) * uint32_t(fz_.base_w) + uint32_t(s.u);
    ref_.composite(s.u, s.w, int(s.s));  // golden's compositing of the sample just checked
    const int64_t a = ref_.alpha_acc(s.u, s.w);
    const auto c = ref_.color_acc(s.u, s.w);
    if (w.addr != addr || w.a != a || w.r != c[0] || w.g != c[1] || w.b != c[2]) {
      std::ostringstream os;
      os << "rendering pipeline " << w.lane << " base-plane write for the sample (i,j,k)=(" << s.i << "," << s.j << ","
         << s.k << ") cycle " << cycle << ": expected pixel " << addr << " = (a " << a << ", r " << c[0] << ", g " << c[1]
         << ", b " << c[2] << "), got pixel " << w.addr << " = (a " << w.a << ", r " << w.r << ", g " << w.g << ", b "
         << w.b << ")";
      return fail(os.str());
    }
    return true;
  }

  bool end_frame(const Image& baseplane, uint64_t samples) override {
    if (!errors_.empty()) return false;
    if (samples != golden_samples_) {
      std::string m = "the frame composited " + std::to_string(samples) + " samples, golden-fixed " +
                      std::to_string(golden_samples_);
      for (size_t x = 0; x < s_.size(); ++x)
        if (s_[x] >= 0) {
          m += "; first missing (i,j,k)=(" + std::to_string(lo_ + int(x % size_t(ni_))) + "," +
               std::to_string(lo_ + int((x / size_t(ni_)) % size_t(nj_))) + "," +
               std::to_string(int(x / (size_t(ni_) * size_t(nj_)))) + ")";
          break;
        }
      return fail(m);
    }
    const ImageError e = compare_images(baseplane, golden_);
    if (e.max_abs != 0) return fail("the base plane differs from golden-fixed (max abs " + std::to_string(e.max_abs) + ")");
    return true;
  }

  const std::vector<std::string>& errors() const override { return errors_; }
  uint64_t checked_samples() const override { return checked_samples_; }
  uint64_t checked_writes() const override { return checked_writes_; }
  uint64_t golden_samples() const override { return golden_samples_; }
  const Image& golden_baseplane() const override { return golden_; }

 private:
  static constexpr int32_t kNone = -1, kSeen = -2;
  size_t at(int i, int j, int k) const {
    return (size_t(k) * size_t(nj_) + size_t(j - lo_)) * size_t(ni_) + size_t(i - lo_);
  }
  bool fail(const std::string& m) {
    if (errors_.empty()) errors_.push_back(m);
    return false;
  }
  const Factorization& fz_;
  FixedCompositor ref_;  // the base plane as golden-fixed composites the samples the core sent
  int lo_ = 0, ni_ = 0, nj_ = 0, np_ = 1;
  std::vector<int32_t> s_;    // by slot: golden-fixed's sample, kNone, or kSeen once the core sent it
  std::vector<uint32_t> uw_;  // its ray, w << 16 | u
  // The samples a rendering pipeline has taken and not yet written back, in order (a few cycles).
  struct Fifo {
    std::array<ObservedSample, 16> q;
    size_t head = 0, n = 0;
    bool empty() const { return n == 0; }
    bool push(const ObservedSample& s) {
      if (n == q.size()) return false;
      q[(head + n++) & (q.size() - 1)] = s;
      return true;
    }
    ObservedSample pop() {
      const ObservedSample s = q[head];
      head = (head + 1) & (q.size() - 1);
      --n;
      return s;
    }
  };
  std::vector<Fifo> lanes_;
  Image golden_;
  uint64_t golden_samples_ = 0, checked_samples_ = 0, checked_writes_ = 0;
  std::vector<std::string> errors_;
};

}  // namespace

std::unique_ptr<Cosim> make_golden_fixed_cosim(const CosimFrame& f) { return std::make_unique<GoldenFixedCosim>(f); }

}  // namespace ppconv
