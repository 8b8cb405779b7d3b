// Fuzzes the API's request validation: bytes as a JSON body into the match
// and task parsers, and as a query string into the list and history query
// parsers. Each must answer without crashing; a refusal is a 400
// request.invalid naming at least one field, and an accepted match body's
// normalised config must validate again to the same config.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/api/list_query.hpp"
#include "server/api/match_request.hpp"
#include "server/api/task_request.hpp"

namespace {

using hamr::server::api::ApiError;

void check_refusal(const ApiError& error) {
  if (error.status != 400 || error.code != "request.invalid" || error.details.empty()) {
    std::abort();
  }
}

// "a=1&b=2" split on '&' and '=' without decoding (the fuzzer supplies the
// decoded text directly).
hamr::server::api::QueryParams query_of(std::string_view text) {
  std::vector<std::pair<std::string, std::string>> pairs;
  while (!text.empty()) {
    const auto amp = text.find('&');
    const auto pair = text.substr(0, amp);
    const auto eq = pair.find('=');
    pairs.emplace_back(std::string(pair.substr(0, eq)),
                       eq == std::string_view::npos ? "" : std::string(pair.substr(eq + 1)));
    text = amp == std::string_view::npos ? std::string_view{} : text.substr(amp + 1);
  }
  return hamr::server::api::make_query_params(pairs);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto body = nlohmann::json::parse(text, nullptr, false);
  if (!body.is_discarded()) {
    if (auto config = hamr::server::api::parse_match_request(body, 1)) {
      const auto normalised = hamr::server::api::config_to_json(*config);
      auto again = hamr::server::api::parse_match_request(normalised, 2);
      if (!again || hamr::server::api::config_to_json(*again) != normalised) {
        std::abort();
      }
    } else {
      check_refusal(config.error());
    }
    if (auto task = hamr::server::api::parse_task_request(body)) {
      const auto line = nlohmann::json::parse(task->inject_line(1), nullptr, false);
      if (!line.is_object() || line.value("type", "") != "inject_task") {
        std::abort();
      }
    } else {
      check_refusal(task.error());
    }
  }
  const auto params = query_of(text);
  if (auto list = hamr::server::api::parse_match_list_query(params); !list) {
    check_refusal(list.error());
  } else if (list->page.limit < 1 || list->page.limit > 1000 || list->page.offset < 0) {
    std::abort();
  }
  for (auto kind : {hamr::server::store::HistoryKind::Events,
                    hamr::server::store::HistoryKind::Messages}) {
    if (auto history = hamr::server::api::parse_history_query(params, kind); !history) {
      check_refusal(history.error());
    } else if (history->filter.from && history->filter.to &&
               *history->filter.from > *history->filter.to) {
      std::abort();
    }
  }
  return 0;
}
