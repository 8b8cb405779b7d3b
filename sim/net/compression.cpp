#include "sim/net/compression.hpp"

#include <zlib.h>

#include <array>

namespace hamr::sim::net {

std::string compress(std::string_view bytes, int level) {
  z_stream stream{};
  if (deflateInit(&stream, level) != Z_OK) {
    return {};
  }
  std::string out;
  out.resize(deflateBound(&stream, static_cast<uLong>(bytes.size())) + 16);
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  stream.avail_in = static_cast<uInt>(bytes.size());
  stream.next_out = reinterpret_cast<Bytef*>(out.data());
  stream.avail_out = static_cast<uInt>(out.size());
  const int result = deflate(&stream, Z_SYNC_FLUSH);
  out.resize(result == Z_OK ? stream.total_out : 0);
  deflateEnd(&stream);
  return out;
}

std::optional<std::string> decompress(std::string_view bytes) {
  z_stream stream{};
  if (inflateInit(&stream) != Z_OK) {
    return std::nullopt;
  }
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  stream.avail_in = static_cast<uInt>(bytes.size());
  std::string out;
  std::array<char, 8192> chunk{};
  int result = Z_OK;
  // A datagram inflates to at most a few times the receive buffer; stop
  // there so a zip bomb cannot cost more than a normal message.
  while (result == Z_OK && stream.avail_in > 0 && out.size() <= 4 * chunk.size()) {
    stream.next_out = reinterpret_cast<Bytef*>(chunk.data());
    stream.avail_out = static_cast<uInt>(chunk.size());
    result = inflate(&stream, Z_SYNC_FLUSH);
    out.append(chunk.data(), chunk.size() - stream.avail_out);
  }
  inflateEnd(&stream);
  if ((result != Z_OK && result != Z_STREAM_END && result != Z_BUF_ERROR) || out.empty()) {
    return std::nullopt;
  }
  return out;
}

}  // namespace hamr::sim::net
