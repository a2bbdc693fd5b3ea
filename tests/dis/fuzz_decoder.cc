// libFuzzer target for everything a hostile datagram reaches: the header and Entity State
// decoders, the plausibility check, and a listener's Ghosts (dead reckoning, blending, timeout).
// Build with clang (docs/dis.md):  dis_fuzz_decoder -max_total_time=60 tests/dis/corpus
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "avalon/dis/listener.h"

namespace {

avalon::DisListener& Listener() {
  static avalon::DisListener listener = [] {
    avalon::DisListenerSettings s;
    s.max_entities = 16;
    s.origin = {36.6, -121.9, 0};
    return avalon::DisListener::WithoutSocket(s);
  }();
  return listener;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  avalon::EntityStatePdu pdu;
  if (avalon::DecodeEntityState(data, size, &pdu) == avalon::DecodeStatus::kOk) {
    // A decoded PDU never claims more octets than it was given.
    if (pdu.WireSize() > size) std::abort();
    (void)avalon::FindImplausibleField(pdu);
  }
  static double now = 0;
  now += 0.05;
  avalon::DisListener& listener = Listener();
  listener.Ingest(data, size, now);
  listener.Refresh(now + 0.01);
  for (const avalon::RemoteEntity& e : listener.entities()) {
    if (!e.position_ned.allFinite() || !e.R_NS.allFinite()) std::abort();
  }
  if (listener.entities().size() > 16) std::abort();
  return 0;
}
