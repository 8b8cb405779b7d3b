#include "sim/net/datagram_io.hpp"

#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace hamr::sim::net {

void Outbox::push(const Endpoint& to, std::string_view bytes, bool nul_terminate) {
  const std::size_t offset = bytes_.size();
  bytes_.append(bytes);
  if (nul_terminate) {
    bytes_.push_back('\0');
  }
  entries_.push_back(Entry{to, offset, bytes_.size() - offset});
}

void Outbox::clear() {
  bytes_.clear();
  entries_.clear();
}

void Outbox::drop_front(std::size_t count) {
  if (count >= entries_.size()) {
    clear();
    return;
  }
  const std::size_t kept_from = entries_[count].offset;
  bytes_.erase(0, kept_from);
  entries_.erase(entries_.begin(), entries_.begin() + static_cast<std::ptrdiff_t>(count));
  for (auto& entry : entries_) {
    entry.offset -= kept_from;
  }
}

DatagramIo::DatagramIo()
    : headers_(kBatch), vectors_(kBatch), addresses_(kBatch), buffers_(kBatch * kMaxDatagram) {}

std::size_t DatagramIo::receive(int fd, SocketId socket, std::deque<Datagram>& inbox) {
  std::size_t received = 0;
  for (;;) {
    for (std::size_t i = 0; i < kBatch; ++i) {
      vectors_[i] = iovec{buffers_.data() + i * kMaxDatagram, kMaxDatagram};
      headers_[i] = mmsghdr{};
      headers_[i].msg_hdr.msg_name = &addresses_[i];
      headers_[i].msg_hdr.msg_namelen = sizeof(sockaddr_storage);
      headers_[i].msg_hdr.msg_iov = &vectors_[i];
      headers_[i].msg_hdr.msg_iovlen = 1;
    }
    const int count = ::recvmmsg(fd, headers_.data(), kBatch, MSG_DONTWAIT, nullptr);
    if (count < 0) {
      if (errno == EINTR || errno == ECONNREFUSED) {
        // ECONNREFUSED is a connected socket's ICMP error, reported once and
        // cleared by this call; the datagrams queued behind it are still
        // there.
        continue;
      }
      // EAGAIN: drained. Anything else concerns this read, not the socket.
      return received;
    }
    for (int i = 0; i < count; ++i) {
      const auto& header = headers_[static_cast<std::size_t>(i)];
      if (header.msg_len == 0) {
        continue;
      }
      Datagram datagram;
      datagram.socket = socket;
      datagram.from.resize(std::min<std::size_t>(header.msg_hdr.msg_namelen,
                                                 datagram.from.capacity()));
      std::memcpy(datagram.from.data(), &addresses_[static_cast<std::size_t>(i)],
                  datagram.from.size());
      datagram.text.assign(buffers_.data() + static_cast<std::size_t>(i) * kMaxDatagram,
                           header.msg_len);
      inbox.push_back(std::move(datagram));
      ++received;
    }
    // recvmmsg with MSG_DONTWAIT stops short of a full batch at EAGAIN, or
    // on a connected socket at an ICMP error that arrived mid-batch; that
    // error stays pending and makes the socket readable again (Asio re-arms
    // the wait, which reports it at once), and the next drain skips it. A
    // datagram arriving after this call raises a new readiness edge.
    if (static_cast<std::size_t>(count) < kBatch) {
      return received;
    }
  }
}

bool DatagramIo::send(int fd, Outbox& outbox, const Endpoint* peer, bool local) {
  const std::size_t total = outbox.entries_.size();
  std::size_t next = 0;
  while (next < total) {
    const std::size_t batch = std::min(kBatch, total - next);
    for (std::size_t i = 0; i < batch; ++i) {
      auto& entry = outbox.entries_[next + i];
      vectors_[i] = iovec{outbox.bytes_.data() + entry.offset, entry.length};
      headers_[i] = mmsghdr{};
      if (peer == nullptr || entry.to != *peer) {
        headers_[i].msg_hdr.msg_name = entry.to.data();
        headers_[i].msg_hdr.msg_namelen = static_cast<socklen_t>(entry.to.size());
      }
      headers_[i].msg_hdr.msg_iov = &vectors_[i];
      headers_[i].msg_hdr.msg_iovlen = 1;
    }
    const int sent = ::sendmmsg(fd, headers_.data(), static_cast<unsigned>(batch), 0);
    if (sent > 0) {
      // A short count: the next datagram failed or the buffer filled; the
      // next call reports which.
      next += static_cast<std::size_t>(sent);
    } else if (sent < 0 && (errno == EINTR || (errno == ECONNREFUSED && !local))) {
      // ECONNREFUSED is the ICMP error of an earlier datagram, reported (and
      // cleared) on this one, which was not sent: try it again.
      continue;
    } else if (sent < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      if (local) {
        outbox.drop_front(next);
        return false;
      }
      pollfd writable{fd, POLLOUT, 0};
      ::poll(&writable, 1, -1);
    } else {
      // The first datagram of the batch was refused: drop it, go on.
      ++next;
    }
  }
  outbox.clear();
  return true;
}

}  // namespace hamr::sim::net
