// FaultyLink: a network that loses, delays, reorders, duplicates and cuts datagrams, in simulated
// time, for testing what a DIS station promises when the network misbehaves (docs/dis.md,
// "Network faults").
//
//   avalon::NetworkFaults faults;
//   faults.loss = 0.3;
//   avalon::FaultyLink link(faults);
//   // every frame, on the one simulated clock [s]:
//   if (publisher.Publish(handle, state) != avalon::UpdateReason::kNone)
//     link.Send(publisher.last_pdu(), publisher.last_pdu_size(), now);
//   link.Deliver(now, [&](const std::uint8_t* d, std::size_t n) { listener.Ingest(d, n, now); });
//
// It sits between any sender and receiver: the Deliver callback may hand a datagram straight to a
// DisListener (deterministic, no sockets) or send it on a UdpSocket over loopback. The faults are
// drawn from a seeded generator, so the same seed and the same sends give the same deliveries.
// Not for the per-substep path: Send stores a copy of the datagram (it allocates).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace avalon {

/// What the link does to each datagram. Every probability is in [0, 1], every time in seconds on
/// the caller's clock. Defaults: a perfect link.
struct NetworkFaults {
  double loss = 0;     ///< probability that a datagram is lost
  double delay = 0;    ///< latency of every datagram [s], >= 0
  double reorder = 0;  ///< probability that a datagram is held back by reorder_delay
  /// Extra latency of a held-back datagram [s], >= 0: the datagrams sent after it overtake it.
  double reorder_delay = 0.3;
  double duplication = 0;        ///< probability that a datagram arrives a second time
  double duplicate_delay = 0.1;  ///< how much later the copy arrives [s], >= 0
  /// Outage: every datagram sent in [outage_start, outage_end) is lost. Empty by default.
  double outage_start = 0;
  double outage_end = 0;
  std::uint64_t seed = 1;  ///< same seed, same faults
};

class FaultyLink {
 public:
  struct Statistics {
    std::uint64_t sent = 0;        ///< datagrams handed to Send
    std::uint64_t lost = 0;        ///< by loss or outage
    std::uint64_t outage = 0;      ///< of which in the outage
    std::uint64_t reordered = 0;   ///< held back
    std::uint64_t duplicated = 0;  ///< delivered twice
    std::uint64_t delivered = 0;   ///< deliveries made, copies included
  };

  /// Throws ConfigError (file "network faults", the field) for a probability outside [0, 1], a
  /// negative or non-finite time, or an outage that ends before it starts.
  explicit FaultyLink(const NetworkFaults& faults);

  /// Hands one datagram to the link at now [s].
  void Send(const std::uint8_t* data, std::size_t size, double now);
  /// Calls deliver(data, size) for every datagram due by now [s], earliest first (in send order
  /// among equal times), and forgets it.
  template <class Sink>
  void Deliver(double now, Sink&& deliver) {
    while (!in_flight_.empty() && in_flight_.front().due <= now) {
      std::pop_heap(in_flight_.begin(), in_flight_.end(), Later);
      InFlight d = std::move(in_flight_.back());
      in_flight_.pop_back();
      ++statistics_.delivered;
      deliver(d.data.data(), d.data.size());
    }
  }
  /// Datagrams sent and not yet delivered (copies included).
  std::size_t in_flight() const { return in_flight_.size(); }
  const Statistics& statistics() const { return statistics_; }
  const NetworkFaults& faults() const { return faults_; }

 private:
  struct InFlight {
    double due = 0;
    std::uint64_t order = 0;
    std::vector<std::uint8_t> data;
  };
  static bool Later(const InFlight& a, const InFlight& b) {
    return a.due > b.due || (a.due == b.due && a.order > b.order);
  }
  void Queue(const std::uint8_t* data, std::size_t size, double due);

  NetworkFaults faults_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::vector<InFlight> in_flight_;  // a min-heap on (due, order)
  std::uint64_t next_order_ = 0;
  Statistics statistics_;
};

}  // namespace avalon
