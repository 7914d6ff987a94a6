#pragma once
// A small client for the CLI's --server options: one JSON request to a flutterlab server.
// httplib stays inside server/http/.
#include <nlohmann/json.hpp>
#include <string>

namespace flutterlab::http {

struct JsonAnswer {
  int status = 0;       // 0: no answer (the error says why)
  nlohmann::json body;  // null when the body is not JSON
  std::string error;
};

/// POSTs `body` to `base_url` + `path` ("http://127.0.0.1:8080", "/v1/jobs/3/full-scale"), with
/// the bearer token when one is given.
JsonAnswer post_json(const std::string& base_url, const std::string& path, const nlohmann::json& body,
                     const std::string& token = "");

}  // namespace flutterlab::http
