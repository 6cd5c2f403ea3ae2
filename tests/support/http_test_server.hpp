#pragma once
// A real HTTP/1.1 server on 127.0.0.1 (ephemeral port) for the VLM backend
// tests, with scripted behaviours: a normal reply (after an optional delay),
// a truncated body, or a dropped connection. Keeps connections alive between
// requests, serves each connection on its own thread, and records every
// request it read.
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

  int port() const { return port_; }
  // "http://127.0.0.1:<port>/v1"
  std::string base_url() const;
  std::vector<RecordedRequest> requests() const;
  int request_count() const;
  // The most requests being handled at the same moment so far.
  int max_in_flight() const { return max_in_flight_; }
  // Stops accepting, closes every connection and joins the threads (idempotent).
  void stop();

 private:
  void accept_loop();
  void serve(int fd);
  bool read_request(int fd, std::string* buffer, RecordedRequest* request);
  void act(int fd, const ScriptedResponse& response, bool* keep_open);
  void close_connection(int fd);

  Handler handler_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  std::thread acceptor_;
  mutable std::mutex mutex_;
  std::condition_variable stop_signal_;
  std::vector<std::thread> workers_;
  std::vector<int> open_fds_;
  std::vector<RecordedRequest> requests_;
  std::atomic<int> in_flight_{0};
  std::atomic<int> max_in_flight_{0};
};

// A CreateChatCompletionResponse body answering `content`.
std::string chat_completion_body(const std::string& content, long prompt_tokens = 12,
                                 long completion_tokens = 3, const std::string& model = "test-model");
// A 200 response with chat_completion_body(content).
ScriptedResponse chat_reply(const std::string& content);
// An OpenAI-style error body {"error": {"message": ..., "type": ...}} with `status`.
ScriptedResponse error_reply(int status, const std::string& message);

}  // namespace stegnav::test
