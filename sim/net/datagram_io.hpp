#pragma once

#include <sys/socket.h>

#include <cstddef>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include "sim/net/datagram.hpp"

namespace hamr::sim::net {

// The datagrams one socket still has to send, in the order they were
// queued; the payloads share one buffer so queuing allocates nothing once
// the buffers have grown to a cycle's traffic. Not thread-safe.
class Outbox {
 public:
  // Queues `bytes` for `to`, followed by one NUL byte if `nul_terminate`.
  void push(const Endpoint& to, std::string_view bytes, bool nul_terminate);

  [[nodiscard]] bool empty() const { return entries_.empty(); }
  [[nodiscard]] std::size_t size() const { return entries_.size(); }
  void clear();
  // Forgets the first `count` datagrams (those sent), keeping the rest in
  // order.
  void drop_front(std::size_t count);

 private:
  friend class DatagramIo;
  struct Entry {
    Endpoint to;
    std::size_t offset = 0;
    std::size_t length = 0;
  };
  std::string bytes_;
  std::vector<Entry> entries_;
};

// Batched UDP I/O on a native socket descriptor: recvmmsg(2) drains every
// datagram waiting on a socket in as few calls as there are batches, and
// sendmmsg(2) sends an Outbox the same way, instead of one recvfrom/sendto
// per datagram. Owns the reusable message headers and receive buffers (one
// DatagramIo serves every socket of a Network). Single-threaded; not
// thread-safe.
class DatagramIo {
 public:
  // Datagrams handled per recvmmsg/sendmmsg call.
  static constexpr std::size_t kBatch = 32;

  DatagramIo();
  DatagramIo(const DatagramIo&) = delete;
  DatagramIo& operator=(const DatagramIo&) = delete;

  // Receives every datagram waiting on the non-blocking socket `fd`, until
  // the kernel answers EAGAIN, and appends them to `inbox` oldest first,
  // tagged with `socket`. A payload longer than kMaxDatagram is truncated
  // to kMaxDatagram bytes (the rest is lost, as with rcssserver's buffer);
  // empty datagrams are dropped. A connected socket's pending ICMP error
  // (ECONNREFUSED: an earlier datagram to its peer found no one) is skipped;
  // other receive errors end the drain (the next readiness tries again).
  // Returns the number appended.
  std::size_t receive(int fd, SocketId socket, std::deque<Datagram>& inbox);

  // Sends every datagram of `outbox` from the non-blocking socket `fd`, in
  // order, and empties it. A datagram the kernel refuses (EMSGSIZE for one
  // over 65507 bytes, an unreachable address) is dropped and the rest are
  // still sent, as a lone sendto would have dropped it; a full send buffer
  // is waited out, as a blocking sendto would. If `peer` is given, `fd` is
  // connected to it and datagrams for `peer` go without an address, so the
  // kernel uses the socket's cached route instead of looking one up per
  // datagram; a refusal reported by an earlier datagram's ICMP error
  // (ECONNREFUSED, which only a connected socket gets) does not drop the
  // datagram it surfaces on.
  // A `local` (AF_UNIX) socket differs in two ways: a full buffer (EAGAIN:
  // the peer's queue is full until it reads) stops the send instead of
  // being waited out, leaving the unsent datagrams in `outbox` in order;
  // and ECONNREFUSED means the peer's socket is gone, so that datagram is
  // dropped. Returns whether `outbox` was emptied.
  bool send(int fd, Outbox& outbox, const Endpoint* peer = nullptr, bool local = false);

 private:
  std::vector<mmsghdr> headers_;
  std::vector<iovec> vectors_;
  std::vector<sockaddr_storage> addresses_;
  std::vector<char> buffers_;
};

}  // namespace hamr::sim::net
