#include "workcell/serve/server.hpp"

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "assets.hpp"
#include "workcell/report/gantt.hpp"

namespace workcell::serve {

using Json = nlohmann::json;

bool isLoopback(const std::string& host) {
  if (host == "localhost" || host == "::1" || host == "[::1]") return true;
  // 127.0.0.0/8, written as four numbers
  if (host.rfind("127.", 0) != 0) return false;
  int dots = 0;
  for (char c : host) {
    if (c == '.') {
      ++dots;
    } else if (c < '0' || c > '9') {
      return false;
    }
  }
  return dots == 3;
}

namespace {

// JSON of text that came from a request: bytes that are not UTF-8 are replaced, never thrown on
std::string dumpSafe(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

void sendError(httplib::Response& res, int status, const std::string& error) {
  res.status = status;
  res.set_content(dumpSafe(Json{{"error", error}}) + "\n", "application/json");
}

// the page itself holds no data: it loads without the token, and then sends it with every request
bool isPageAsset(const std::string& path) { return path == "/" || path == "/app.js" || path == "/style.css"; }

// compares without stopping at the first difference, so the time taken says nothing of the token
bool sameToken(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t k = 0; k < a.size(); ++k) diff |= static_cast<unsigned char>(a[k] ^ b[k]);
  return diff == 0;
}

// the Host header without its port
std::string hostName(const std::string& host) {
  if (!host.empty() && host.front() == '[') {
    const auto close = host.find(']');
    return close == std::string::npos ? host : host.substr(0, close + 1);
  }
  return host.substr(0, host.find(':'));
}

}  // namespace

struct Server::Impl {
  LiveBoard& board;
  ServerOptions options;
  httplib::Server http;
  int port = 0;
  std::thread thread;
  std::atomic<bool> ended{false};  // listen returned

  Impl(LiveBoard& b, ServerOptions o) : board(b), options(std::move(o)) {}

  // the token, when there is one; on a loopback bind without one, a Host naming this machine, so that
  // a page of another site cannot reach the server through a name it points at 127.0.0.1
  bool admitted(const httplib::Request& req, httplib::Response& res) const {
    if (!options.token.empty()) {
      if (req.method == "GET" && isPageAsset(req.path)) return true;
      std::string given;
      const std::string auth = req.get_header_value("Authorization");
      if (auth.rfind("Bearer ", 0) == 0) given = auth.substr(7);
      if (given.empty() && req.has_param("token")) given = req.get_param_value("token");
      if (given.empty()) {
        sendError(res, 401, "this server needs its token: send 'Authorization: Bearer TOKEN' or add ?token=TOKEN");
        return false;
      }
      if (!sameToken(given, options.token)) {
        sendError(res, 403, "the token does not match");
        return false;
      }
      return true;
    }
    const std::string host = hostName(req.get_header_value("Host"));
    if (!isLoopback(host)) {
      sendError(res, 403, "this server answers requests to a loopback address only (Host was '" + host + "')");
      return false;
    }
    return true;
  }

  void route() {
    http.set_payload_max_length(64 * 1024);
    // a browser's idle keep-alive connection must not hold stop() for long
    http.set_keep_alive_timeout(1);
    http.set_default_headers({{"Cache-Control", "no-store"},
                              {"X-Content-Type-Options", "nosniff"},
                              {"Content-Security-Policy", "default-src 'self'; img-src 'self' data:"},
                              {"Referrer-Policy", "no-referrer"}});
    http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      return admitted(req, res) ? httplib::Server::HandlerResponse::Unhandled
                                : httplib::Server::HandlerResponse::Handled;
    });
    // httplib calls this outside its own try: nothing may escape it
    http.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
      if (!res.body.empty()) return;
      try {
        if (res.status == 404) {
          sendError(res, 404, "no such resource: " + req.method + " " + req.path);
        } else if (res.status == 413) {
          sendError(res, 413, "the request body is too large (at most 64 KiB)");
        } else {
          sendError(res, res.status, "the request could not be served (" + std::to_string(res.status) + ")");
        }
      } catch (...) {
        res.body = "{\"error\":\"the request could not be served\"}\n";
      }
    });
    http.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
      std::string what = "unknown error";
      try {
        std::rethrow_exception(ep);
      } catch (const std::exception& e) {
        what = e.what();
      } catch (...) {
      }
      sendError(res, 500, "the server failed: " + what);
    });

    http.Get("/", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(assets::k_index_html, "text/html; charset=utf-8");
    });
    http.Get("/app.js", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(assets::k_app_js, "text/javascript; charset=utf-8");
    });
    http.Get("/style.css", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(assets::k_style_css, "text/css; charset=utf-8");
    });
    http.Get("/api/state", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(board.stateJson() + "\n", "application/json");
    });
    http.Get("/api/events", [this](const httplib::Request& req, httplib::Response& res) {
      std::size_t from = 0;
      if (req.has_param("from")) {
        const std::string text = req.get_param_value("from");
        if (text.empty() || text.size() > 12 || text.find_first_not_of("0123456789") != std::string::npos) {
          sendError(res, 400, "from: expected a whole number of events, found '" + text + "'");
          return;
        }
        from = std::stoull(text);
      }
      std::string body = "[";
      bool first = true;
      for (const auto& line : board.eventsFrom(from)) {
        body += first ? "" : ",";
        body += line;
        first = false;
      }
      res.set_content(body + "]\n", "application/json");
    });
    http.Get("/api/gantt.svg", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(report::ganttSvg({board.gantt()}), "image/svg+xml");
    });
    http.Get("/api/frame.png", [this](const httplib::Request&, httplib::Response& res) {
      std::string png = board.frame();
      if (png.empty()) {
        sendError(res, 404, "no frame yet (frames come from physics episodes)");
        return;
      }
      res.set_content(std::move(png), "image/png");
    });
    // (.+): httplib has decoded the path, so a task name may hold a '/'
    http.Post("/api/human/(.+)", [this](const httplib::Request& req, httplib::Response& res) { report(req, res); });
  }

  void report(const httplib::Request& req, httplib::Response& res) {
    // JSON only: a form or text/plain post of another site would not be let through by a preflight
    const std::string type = req.get_header_value("Content-Type");
    if (type.rfind("application/json", 0) != 0) {
      sendError(res, 415, "expected Content-Type: application/json");
      return;
    }
    const std::string task = req.matches[1];
    const Json body = Json::parse(req.body, nullptr, false);
    if (body.is_discarded()) {
      sendError(res, 400, "the body is not JSON; expected {\"status\": \"done\"} or {\"status\": \"failed\", \"reason\": \"...\"}");
      return;
    }
    if (!body.is_object()) {
      sendError(res, 400, "the body must be a JSON object with \"status\"");
      return;
    }
    for (const auto& [key, value] : body.items()) {
      if (key != "status" && key != "reason") {
        sendError(res, 400, "unknown key '" + key + "'; expected \"status\" and, for a failure, \"reason\"");
        return;
      }
    }
    const auto status = body.find("status");
    if (status == body.end() || !status->is_string() || (*status != "done" && *status != "failed")) {
      sendError(res, 400, "\"status\" must be \"done\" or \"failed\"");
      return;
    }
    HumanReport r;
    r.failed = *status == "failed";
    if (const auto reason = body.find("reason"); reason != body.end()) {
      if (!reason->is_string()) {
        sendError(res, 400, "\"reason\" must be a string");
        return;
      }
      r.reason = reason->get<std::string>();
    }
    if (r.failed && r.reason.find_first_not_of(" \t\r\n") == std::string::npos) {
      sendError(res, 400, "a failed task needs a \"reason\"");
      return;
    }
    if (r.reason.size() > 500) {
      sendError(res, 400, "\"reason\" is longer than 500 characters");
      return;
    }
    if (auto refused = board.report(task, r)) {
      sendError(res, refused->status, refused->error);
      return;
    }
    res.set_content(dumpSafe(Json{{"task", task}, {"status", *status}}) + "\n", "application/json");
  }
};

Server::Server(LiveBoard& board, ServerOptions options) : impl_(std::make_unique<Impl>(board, std::move(options))) {
  const ServerOptions& o = impl_->options;
  if (!isLoopback(o.bind) && o.token.empty()) {
    throw std::invalid_argument("--bind " + o.bind + ": a bind other than loopback needs --token, which every request "
                                "must then carry");
  }
  if (o.port < 0 || o.port > 65535) throw std::invalid_argument("--port: expected 0 to 65535");
  impl_->route();
  if (o.port == 0) {
    impl_->port = impl_->http.bind_to_any_port(o.bind);
    if (impl_->port < 0) impl_->port = 0;
  } else if (impl_->http.bind_to_port(o.bind, o.port)) {
    impl_->port = o.port;
  }
  if (impl_->port <= 0) {
    throw std::runtime_error("cannot listen on " + o.bind + ":" + std::to_string(o.port) +
                             " (is the port in use, or the address not this machine's?)");
  }
}

Server::~Server() { stop(); }

int Server::port() const { return impl_->port; }

void Server::start() {
  impl_->thread = std::thread([this] {
    impl_->http.listen_after_bind();
    impl_->ended = true;
  });
  // stop() right after start() must find the server listening, or the thread would never end
  while (!impl_->http.is_running() && !impl_->ended) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

void Server::stop() {
  impl_->http.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

}  // namespace workcell::serve
