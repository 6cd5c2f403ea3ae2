#pragma once
// A real HTTP/1.1 server on 127.0.0.1 (ephemeral port) for the VLM backend
// tests, with scripted behaviours: a normal reply (after an optional delay),
// a truncated body, or a dropped connection. Keeps connections alive between
// requests, serves each connection on its own thread, and records every
// request it read. Here too, the socket and HTTP plumbing it shares with
// FaultServer (fault_server.hpp): LoopbackListener, read_http_request,
// send_all and http_response_head.
#include <atomic>
#include <condition_variable>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace stegnav::test {

struct RecordedRequest {
  std::string method;                         // "POST"
  std::string path;                           // "/v1/chat/completions"
  std::map<std::string, std::string> headers;  // names in lower case, values trimmed
  std::string body;
};

// Listens on 127.0.0.1 (a free port), accepts on a thread of its own and
// serves each connection on a thread of its own with `serve(fd)`, closing the
// socket when it returns; stop() wakes every connection blocked in recv() and
// joins the threads. Declare it as the last member of the server it serves,
// so that it starts after and stops before everything `serve` uses.
class LoopbackListener {
 public:
  using ConnectionHandler = std::function<void(int fd)>;

  // `who` names the server in errors ("<who>: cannot listen on ..."); throws
  // stegnav::Error when it cannot listen.
  LoopbackListener(const std::string& who, ConnectionHandler serve);
  ~LoopbackListener();
  LoopbackListener(const LoopbackListener&) = delete;
  LoopbackListener& operator=(const LoopbackListener&) = delete;

  int port() const { return port_; }
  // "http://127.0.0.1:<port>/v1"
  std::string base_url() const;
  bool stopping() const { return stopping_; }
  // Waits `ms` milliseconds unless stop() comes first; false when it did.
  bool wait_unless_stopped(int ms);
  // Stops accepting, closes every connection and joins the threads (idempotent).
  void stop();

 private:
  void accept_loop();
  void close_connection(int fd);

  ConnectionHandler serve_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  std::mutex mutex_;  // guards workers_ and open_fds_; stop_signal_ waits on it
  std::condition_variable stop_signal_;
  std::vector<std::thread> workers_;
  std::vector<int> open_fds_;
  std::thread acceptor_;
};

// Reads one request from `fd` (the head up to the blank line, then a body of
// its Content-Length), starting with what `buffer` holds and leaving there
// what follows the request; false when the connection closes first.
bool read_http_request(int fd, std::string* buffer, RecordedRequest* request);

// Sends everything (no SIGPIPE when the client has gone); false on failure.
bool send_all(int fd, const std::string& data);

// A response head: the status line, Content-Type, Content-Length, `headers`
// and the blank line.
std::string http_response_head(int status, const std::string& reason, const std::string& content_type,
                               size_t content_length, const std::vector<std::pair<std::string, std::string>>& headers);

struct ScriptedResponse {
  enum class Action {
    respond,   // status, headers and body
    truncate,  // headers announcing the whole body, half of it, then close
    drop,      // close the connection without a byte
  };
  Action action = Action::respond;
  int status = 200;
  std::vector<std::pair<std::string, std::string>> headers;  // extra headers
  std::string body;
  int delay_ms = 0;  // wait before acting (cut short when the server stops)
};

class HttpTestServer {
 public:
  // Called for every request with its 0-based index (in arrival order).
  using Handler = std::function<ScriptedResponse(const RecordedRequest&, int index)>;

  // Binds 127.0.0.1 on a free port and starts serving; throws stegnav::Error
  // when it cannot.
  explicit HttpTestServer(Handler handler);
  ~HttpTestServer();
  HttpTestServer(const HttpTestServer&) = delete;
  HttpTestServer& operator=(const HttpTestServer&) = delete;

  // A handler answering request i with responses[i], and the last one after.
  static Handler sequence(std::vector<ScriptedResponse> responses);

  int port() const { return listener_.port(); }
  // "http://127.0.0.1:<port>/v1"
  std::string base_url() const { return listener_.base_url(); }
  std::vector<RecordedRequest> requests() const;
  int request_count() const;
  // The most requests being handled at the same moment so far.
  int max_in_flight() const { return max_in_flight_; }
  // Stops accepting, closes every connection and joins the threads (idempotent).
  void stop();

 private:
  void serve(int fd);
  void act(int fd, const ScriptedResponse& response, bool* keep_open);

  Handler handler_;
  mutable std::mutex mutex_;  // guards requests_
  std::vector<RecordedRequest> requests_;
  std::atomic<int> in_flight_{0};
  std::atomic<int> max_in_flight_{0};
  LoopbackListener listener_;  // last: serves with the members above
};

// A CreateChatCompletionResponse body answering `content`.
std::string chat_completion_body(const std::string& content, long prompt_tokens = 12,
                                 long completion_tokens = 3, const std::string& model = "test-model");
// A 200 response with chat_completion_body(content).
ScriptedResponse chat_reply(const std::string& content);
// An OpenAI-style error body {"error": {"message": ..., "type": ...}} with `status`.
ScriptedResponse error_reply(int status, const std::string& message);

}  // namespace stegnav::test
