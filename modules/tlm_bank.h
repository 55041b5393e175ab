// ppconv — one bank of the skewed voxel memory (section 5.1, equations 10-12) as a loosely-timed
// TLM-2.0 target (the tlm level). The bank holds the words the host loads, laid out as the cycle
// level's MemoryBank (the driver's layout). A word is as wide as a voxel: 1 byte for 8-bit
// volumes, 2 (host byte order) for 16-bit ones; the byte address space is word index * word_bytes().
//
// b_transport serves READ and WRITE bursts of data_length / word_bytes() words, one per T_m, and
// annotates that occupancy on the delay. A burst is contiguous (generic-payload semantics) unless
// it carries a GatherExtension: then beat b reads word index[b] (the address generator's row is
// contiguous in the bank only when the sheared i axis is storage x). The bank is
// pipelined: a word leaves kAccessLatency cycles after its request, which the annotation of the
// burst does not include (the next burst is requested while the last word is on its way; the
// latency is counted once, in the frame's drain). transport_dbg is the host's backdoor (load,
// fault injection), untimed, contiguous only.
#pragma once
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include <cstdint>
#include <utility>
#include <vector>


namespace ppconv::hw {

// Zero-initialised host memory for the tlm level's large arrays (a bank's words, the convolution
// block's ring of slices): taken from the OS directly and, from 256 KB on Linux, 2 MB aligned and
// advised for transparent huge pages, so that first touching it costs a page fault per 2 MB
// rather than per 4 KB (page faults are what the elaboration of a large frame spends most of its
// time on). A host speed-up only: the contents are those of a zeroed std::vector.
class HostBytes {
 public:
  HostBytes() = default;
  explicit HostBytes(size_t bytes);
  ~HostBytes();
  HostBytes(HostBytes&& o) noexcept { swap(o); }
  HostBytes& operator=(HostBytes&& o) noexcept {
    swap(o);
    return *this;
  }
  HostBytes(const HostBytes&) = delete;
  HostBytes& operator=(const HostBytes&) = delete;
  unsigned char* data() { return p_; }
  const unsigned char* data() const { return p_; }
  size_t size() const { return n_; }

 private:
  void swap(HostBytes& o) noexcept {
    std::swap(p_, o.p_);
    std::swap(n_, o.n_);
    std::swap(base_, o.base_);
    std::swap(mapped_, o.mapped_);
  }
  unsigned char* p_ = nullptr;
  size_t n_ = 0;
  void* base_ = nullptr;  // what to give back, and its length (0: from calloc)
  size_t mapped_ = 0;
};

// Zeroed host memory handed out in pieces from blocks of at least 2 MB (HostBytes): the tlm
// level's arrays (the banks' words, the convolution block's buffers) share huge pages, so that a
// small frame's first touch costs a page fault or two instead of one per 4 KB. A piece lives as
// long as the arena.
class HostArena {
 public:
  unsigned char* take(size_t bytes);  // 64-byte aligned

 private:
  std::vector<HostBytes> blocks_;
  size_t used_ = 0;  // of the last block
};

// Per-beat word indices of a burst (a gather/scatter list). Mandatory for the bank when present:
// beats = data_length / 2 entries.
struct GatherExtension : tlm::tlm_extension<GatherExtension> {
  const int64_t* index = nullptr;
  size_t beats = 0;
  tlm::tlm_extension_base* clone() const override { return new GatherExtension(*this); }
  void copy_from(const tlm::tlm_extension_base& e) override { *this = static_cast<const GatherExtension&>(e); }
};

class TlmBank : public sc_core::sc_module {
 public:
  static constexpr int kAccessLatency = 1;  // cycles from a word's request to its data (as MemoryBank)

  tlm_utils::simple_target_socket<TlmBank> socket;

  // `words` words of word_bytes: 1 (voxels of up to 8 bits) or 2. mem: where the bank keeps them,
  // zeroed memory of size_bytes() its owner keeps (the top holds every bank's in one block); null:
  // the bank allocates its own.
  TlmBank(sc_core::sc_module_name name, int bank, size_t words, const sc_core::sc_time& memory_cycle,
          int word_bytes = 2, unsigned char* mem = nullptr);
  static size_t size_bytes(size_t words, int word_bytes) { return words * (word_bytes == 1 ? 1 : 2); }
  static int word_bytes_for(int voxel_bits) { return voxel_bits <= 8 ? 1 : 2; }

  int bank() const { return n_; }
  uint64_t words_read() const { return words_read_; }
  uint64_t transactions() const { return transactions_; }
  uint64_t gathers() const { return gathers_; }
  size_t size() const { return words_; }  // words
  int word_bytes() const { return wb_; }

 private:
  void b_transport(tlm::tlm_generic_payload& t, sc_core::sc_time& delay);
  unsigned int transport_dbg(tlm::tlm_generic_payload& t);

  int n_;
  sc_core::sc_time tm_;
  sc_core::sc_time burst_time_ = sc_core::SC_ZERO_TIME;  // tm_ * burst_beats_
  size_t burst_beats_ = 0;
  int wb_;
  size_t words_;
  HostBytes own_;                // the words when the bank allocates them
  unsigned char* mem_ = nullptr;  // V^3/N_p words, 0 until the host's load
  uint64_t words_read_ = 0, transactions_ = 0, gathers_ = 0;
};

}  // namespace ppconv::hw
