#include "server/http/json_client.hpp"

#include <httplib.h>

#include "server/json/json_text.hpp"

namespace flutterlab::http {

JsonAnswer post_json(const std::string& base_url, const std::string& path, const nlohmann::json& body,
                     const std::string& token) {
  JsonAnswer a;
  httplib::Client c(base_url);
  c.set_connection_timeout(5, 0);
  c.set_read_timeout(60, 0);
  httplib::Headers headers;
  if (!token.empty()) headers.emplace("Authorization", "Bearer " + token);
  const auto r = c.Post(path.c_str(), headers, server::to_json_text(body), "application/json");
  if (!r) {
    a.error = "no answer from " + base_url + " (" + httplib::to_string(r.error()) + ")";
    return a;
  }
  a.status = r->status;
  a.body = nlohmann::json::parse(r->body, nullptr, false);
  if (a.body.is_discarded()) a.body = nullptr;
  return a;
}

}  // namespace flutterlab::http
