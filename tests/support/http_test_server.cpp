#include "support/http_test_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstring>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"

namespace stegnav::test {
namespace {

std::string trim(const std::string& text) {
  const size_t begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t\r\n") - begin + 1);
}

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

const char* reason_phrase(int status) {
  switch (status) {
    case 200: return "OK";
    case 400: return "Bad Request";
    case 401: return "Unauthorized";
    case 429: return "Too Many Requests";
    case 500: return "Internal Server Error";
    case 503: return "Service Unavailable";
    default: return "Status";
  }
}

// Parses the request line and headers of `head` (without the blank line).
void parse_head(const std::string& head, RecordedRequest* request) {
  size_t line_end = head.find("\r\n");
  const std::string request_line = head.substr(0, line_end);
  const size_t space = request_line.find(' ');
  request->method = request_line.substr(0, space);
  request->path = request_line.substr(space + 1, request_line.rfind(' ') - space - 1);
  while (line_end != std::string::npos) {
    const size_t start = line_end + 2;
    line_end = head.find("\r\n", start);
    const std::string line = head.substr(start, line_end == std::string::npos ? std::string::npos
                                                                              : line_end - start);
    const size_t colon = line.find(':');
    if (colon != std::string::npos) {
      request->headers[lower(trim(line.substr(0, colon)))] = trim(line.substr(colon + 1));
    }
  }
}

}  // namespace

LoopbackListener::LoopbackListener(const std::string& who, ConnectionHandler serve) : serve_(std::move(serve)) {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (listen_fd_ < 0) throw Error(cat(who, ": socket() failed"));
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;  // the kernel picks a free port
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0 ||
      ::listen(listen_fd_, 64) != 0) {
    ::close(listen_fd_);
    throw Error(cat(who, ": cannot listen on 127.0.0.1: ", std::strerror(errno)));
  }
  socklen_t length = sizeof(address);
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&address), &length);
  port_ = ntohs(address.sin_port);
  acceptor_ = std::thread([this] { accept_loop(); });
}

LoopbackListener::~LoopbackListener() { stop(); }

std::string LoopbackListener::base_url() const { return cat("http://127.0.0.1:", port_, "/v1"); }

bool LoopbackListener::wait_unless_stopped(int ms) {
  std::unique_lock<std::mutex> lock(mutex_);
  stop_signal_.wait_for(lock, std::chrono::milliseconds(ms), [this] { return stopping_.load(); });
  return !stopping_;
}

void LoopbackListener::stop() {
  if (stopping_.exchange(true)) return;
  { std::lock_guard<std::mutex> lock(mutex_); }  // a delayed worker is waiting or sees the flag
  stop_signal_.notify_all();
  if (acceptor_.joinable()) acceptor_.join();
  ::close(listen_fd_);
  // wake every worker blocked in recv(), then wait for them
  std::vector<std::thread> workers;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (int fd : open_fds_) ::shutdown(fd, SHUT_RDWR);
    workers.swap(workers_);
  }
  for (std::thread& worker : workers) worker.join();
}

void LoopbackListener::accept_loop() {
  // poll with a short timeout so that stop() is noticed
  while (!stopping_) {
    pollfd waiting{listen_fd_, POLLIN, 0};
    if (::poll(&waiting, 1, 20) <= 0) continue;
    const int fd = ::accept(listen_fd_, nullptr, nullptr);
    if (fd < 0) continue;
    std::lock_guard<std::mutex> lock(mutex_);
    open_fds_.push_back(fd);
    workers_.emplace_back([this, fd] {
      serve_(fd);
      close_connection(fd);
    });
  }
}

void LoopbackListener::close_connection(int fd) {
  std::lock_guard<std::mutex> lock(mutex_);
  open_fds_.erase(std::remove(open_fds_.begin(), open_fds_.end(), fd), open_fds_.end());
  ::close(fd);
}

bool read_http_request(int fd, std::string* buffer, RecordedRequest* request) {
  char chunk[65536];
  // the head, up to the blank line
  size_t head_end = std::string::npos;
  while ((head_end = buffer->find("\r\n\r\n")) == std::string::npos) {
    const ssize_t n = ::recv(fd, chunk, sizeof(chunk), 0);
    if (n <= 0) return false;
    buffer->append(chunk, static_cast<size_t>(n));
  }
  parse_head(buffer->substr(0, head_end), request);
  buffer->erase(0, head_end + 4);
  // the body, by Content-Length
  const auto length = request->headers.find("content-length");
  const size_t body_size = length == request->headers.end() ? 0 : std::stoul(length->second);
  while (buffer->size() < body_size) {
    const ssize_t n = ::recv(fd, chunk, sizeof(chunk), 0);
    if (n <= 0) return false;
    buffer->append(chunk, static_cast<size_t>(n));
  }
  request->body = buffer->substr(0, body_size);
  buffer->erase(0, body_size);
  return true;
}

bool send_all(int fd, const std::string& data) {
  size_t sent = 0;
  while (sent < data.size()) {
    const ssize_t n = ::send(fd, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;
    sent += static_cast<size_t>(n);
  }
  return true;
}

std::string http_response_head(int status, const std::string& reason, const std::string& content_type,
                               size_t content_length, const std::vector<std::pair<std::string, std::string>>& headers) {
  std::string head = cat("HTTP/1.1 ", status, " ", reason, "\r\n", "Content-Type: ", content_type, "\r\n",
                         "Content-Length: ", content_length, "\r\n");
  for (const auto& [name, value] : headers) head += cat(name, ": ", value, "\r\n");
  return head + "\r\n";
}

HttpTestServer::HttpTestServer(Handler handler)
    : handler_(std::move(handler)), listener_("http test server", [this](int fd) { serve(fd); }) {}

HttpTestServer::~HttpTestServer() { stop(); }

HttpTestServer::Handler HttpTestServer::sequence(std::vector<ScriptedResponse> responses) {
  return [responses = std::move(responses)](const RecordedRequest&, int index) {
    return responses.at(std::min(static_cast<size_t>(index), responses.size() - 1));
  };
}

std::vector<RecordedRequest> HttpTestServer::requests() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return requests_;
}

int HttpTestServer::request_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(requests_.size());
}

void HttpTestServer::stop() { listener_.stop(); }

void HttpTestServer::serve(int fd) {
  std::string buffer;
  bool keep_open = true;
  while (keep_open && !listener_.stopping()) {
    RecordedRequest request;
    if (!read_http_request(fd, &buffer, &request)) break;
    int index = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      index = static_cast<int>(requests_.size());
      requests_.push_back(request);
    }
    const int now = ++in_flight_;
    for (int seen = max_in_flight_; now > seen && !max_in_flight_.compare_exchange_weak(seen, now);) {
    }
    ScriptedResponse response;
    try {
      response = handler_(request, index);
    } catch (const std::exception& e) {
      response = error_reply(500, cat("test handler threw: ", e.what()));
    }
    act(fd, response, &keep_open);
    --in_flight_;
  }
}

void HttpTestServer::act(int fd, const ScriptedResponse& response, bool* keep_open) {
  if (response.delay_ms > 0) listener_.wait_unless_stopped(response.delay_ms);
  if (response.action == ScriptedResponse::Action::drop || listener_.stopping()) {
    *keep_open = false;
    return;
  }
  const std::string head = http_response_head(response.status, reason_phrase(response.status), "application/json",
                                               response.body.size(), response.headers);
  if (response.action == ScriptedResponse::Action::truncate) {
    send_all(fd, head + response.body.substr(0, response.body.size() / 2));
    *keep_open = false;
    return;
  }
  *keep_open = send_all(fd, head + response.body);
}

std::string chat_completion_body(const std::string& content, long prompt_tokens,
                                 long completion_tokens, const std::string& model) {
  const nlohmann::json body = {
      {"id", "chatcmpl-test"},
      {"object", "chat.completion"},
      {"created", 1700000000},
      {"model", model},
      {"choices",
       {{{"index", 0},
         {"finish_reason", "stop"},
         {"logprobs", nullptr},
         {"message", {{"role", "assistant"}, {"content", content}, {"refusal", nullptr}}}}}},
      {"usage",
       {{"prompt_tokens", prompt_tokens},
        {"completion_tokens", completion_tokens},
        {"total_tokens", prompt_tokens + completion_tokens}}}};
  return body.dump();
}

ScriptedResponse chat_reply(const std::string& content) {
  ScriptedResponse response;
  response.body = chat_completion_body(content);
  return response;
}

ScriptedResponse error_reply(int status, const std::string& message) {
  ScriptedResponse response;
  response.status = status;
  response.body = nlohmann::json({{"error", {{"message", message}, {"type", "test_error"}}}}).dump();
  return response;
}

}  // namespace stegnav::test
