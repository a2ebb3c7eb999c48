// The page and the HTTP API of `workcell serve`, on cpp-httplib.
#pragma once

#include <memory>
#include <string>

#include "workcell/serve/live_board.hpp"

namespace workcell::serve {

/// Where and how the server listens.
struct ServerOptions {
  std::string bind = "127.0.0.1";
  int port = 8765;  ///< 0: any free port (see Server::port)
  /// When not empty, every request must carry it: `Authorization: Bearer T`, or `?token=T` in the URL
  /// (what the page's address holds). Required for a bind other than loopback.
  std::string token;
};

/// True for 127.0.0.0/8, ::1 and "localhost".
bool isLoopback(const std::string& host);

/// Serves the page (its own HTML, CSS and JavaScript, nothing else) and the API:
///   GET  /api/state            the board's state (LiveBoard::stateJson)
///   GET  /api/events?from=N    event lines from N on, as a JSON array
///   GET  /api/gantt.svg        the Gantt chart so far
///   GET  /api/frame.png        the last rendered frame (404 before the first, or for a nominal episode)
///   POST /api/human/TASK       {"status": "done"|"failed", "reason": "..."}
/// Every error is a 4xx with {"error": "..."}.
class Server {
 public:
  /// Binds at once; throws std::invalid_argument for a non-loopback bind without a token, and
  /// std::runtime_error when the address cannot be bound.
  Server(LiveBoard& board, ServerOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;
  /// The port bound (the one chosen, for port 0).
  int port() const;
  /// Answers requests on a thread of its own until stop().
  void start();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace workcell::serve
