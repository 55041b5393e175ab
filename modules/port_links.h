// ppconv — the channels bound to a module's ports, taken once at the end of elaboration.
//
// A clocked process that reads and writes its ports every cycle goes through the port object to
// the channel each time; the port objects (sc_vector allocates each on its own) lie scattered over
// the heap, and on a large frame the delay lines evict them from the cache between cycles. A
// module keeps the channels' interfaces instead, in its own members, and uses the ports only to
// bind. Behaviour is the same: the interface is what the port itself calls.
#pragma once
#include <systemc>

#include <vector>

namespace ppconv::hw {

template <class T>
using InLink = const sc_core::sc_signal_in_if<T>*;
template <class T>
using OutLink = sc_core::sc_signal_inout_if<T>*;

template <class T>
InLink<T> link(sc_core::sc_in<T>& p) {
  return p.operator->();
}
template <class T>
OutLink<T> link(sc_core::sc_inout<T>& p) {
  return p.operator->();
}
template <class Port>
auto links(sc_core::sc_vector<Port>& ports) {
  std::vector<decltype(link(ports[0]))> r;
  r.reserve(ports.size());
  for (auto& p : ports) r.push_back(link(p));
  return r;
}

}  // namespace ppconv::hw
