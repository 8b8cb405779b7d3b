#pragma once

#include <deque>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cli/net/transport.hpp"

namespace hamr::cli::testing {

// A Transport that records every request and answers from a script: a
// queue of responses (or errors) for send(), and a list of messages (then
// an end) for the one stream open_stream() returns. Not thread-safe.
class FakeTransport final : public net::Transport {
 public:
  struct Script {
    std::deque<tl::expected<net::ApiResponse, net::TransportError>> responses;
    // Standing answers by path (the target before '?'): a request to one
    // of them gets it every time, and takes nothing from `responses`.
    std::map<std::string, net::ApiResponse> routes;
    std::vector<std::string> stream_messages;
    // What the stream says after its messages (a closed connection).
    net::TransportError stream_end{net::TransportError::Kind::Io, "closed by the manager", {}};
    std::vector<net::ApiRequest> requests;
    std::vector<std::string> stream_targets;
    std::vector<bool> download_gzip;
  };

  explicit FakeTransport(Script& script) : script_(script) {}

  tl::expected<net::ApiResponse, net::TransportError> send(
      const net::ApiRequest& request) override {
    script_.requests.push_back(request);
    if (const auto route = script_.routes.find(request.target.substr(0, request.target.find('?')));
        route != script_.routes.end()) {
      return route->second;
    }
    if (script_.responses.empty()) {
      return tl::make_unexpected(
          net::TransportError{net::TransportError::Kind::Connect, "no scripted response", {}});
    }
    auto response = script_.responses.front();
    script_.responses.pop_front();
    return response;
  }

  // As send(); a 2xx body is written to `path` (as the real transport does)
  // and the answer returned without it.
  tl::expected<net::ApiResponse, net::TransportError> download(const net::ApiRequest& request,
                                                               const std::string& path,
                                                               bool gzip) override {
    script_.download_gzip.push_back(gzip);
    auto response = send(request);
    if (response && response->status / 100 == 2) {
      std::ofstream(path, std::ios::binary) << response->body;
      response->saved = response->body.size();
      response->body.clear();
    }
    return response;
  }

  tl::expected<std::unique_ptr<net::Stream>, net::TransportError> open_stream(
      const std::string& target) override {
    script_.stream_targets.push_back(target);
    return std::make_unique<ScriptedStream>(script_);
  }

 private:
  class ScriptedStream final : public net::Stream {
   public:
    explicit ScriptedStream(Script& script) : script_(script) {}
    tl::expected<std::string, net::TransportError> next() override {
      if (next_ < script_.stream_messages.size()) {
        return script_.stream_messages[next_++];
      }
      return tl::make_unexpected(script_.stream_end);
    }

   private:
    Script& script_;
    std::size_t next_ = 0;
  };

  Script& script_;
};

inline net::ApiResponse json_response(int status, std::string body) {
  return {status, "application/json", std::move(body)};
}

}  // namespace hamr::cli::testing
