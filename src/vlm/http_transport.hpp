#pragma once
// One HTTP POST with libcurl, and a pool of connections that doubles as the
// backend's concurrency limit. Private to src/vlm: libcurl stays out of the
// public headers.
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace stegnav::vlm::detail {

struct HttpTimeouts {
  long connect_ms = 10000;  // TCP/TLS connect limit (in milliseconds)
  long total_ms = 120000;   // whole-transfer limit (in milliseconds)
};

struct HttpResponse {
  long status = 0;             // HTTP status; 0 when the transfer failed before one arrived
  std::string body;            // the body as received
  std::string network_error;   // libcurl's message when the transfer failed ("" on success)
  std::optional<double> retry_after_ms;  // from retry-after-ms or Retry-After, when sent
};

// One libcurl easy handle: keeps its connection alive between requests. Not
// thread safe; the pool hands each one to one thread at a time.
class HttpConnection {
 public:
  HttpConnection();
  ~HttpConnection();
  HttpConnection(const HttpConnection&) = delete;
  HttpConnection& operator=(const HttpConnection&) = delete;

  // POSTs `body` with the given extra header lines ("Name: value"). Never
  // throws for transport failures: they come back in network_error.
  HttpResponse post(const std::string& url, const std::vector<std::string>& headers,
                    const std::string& body, const HttpTimeouts& timeouts);

 private:
  void* curl_ = nullptr;  // CURL*
};

// At most `size` connections in use at once, shared by every thread of the
// owning backend: acquire() blocks until one is free.
class ConnectionPool {
 public:
  explicit ConnectionPool(int size);

  class Lease {
   public:
    Lease(ConnectionPool* pool, std::unique_ptr<HttpConnection> connection);
    ~Lease();
    Lease(Lease&& other) noexcept = default;
    Lease(const Lease&) = delete;
    HttpConnection& operator*() { return *connection_; }
    HttpConnection* operator->() { return connection_.get(); }

   private:
    ConnectionPool* pool_;
    std::unique_ptr<HttpConnection> connection_;
  };
  Lease acquire();

 private:
  void release(std::unique_ptr<HttpConnection> connection);

  std::mutex mutex_;
  std::condition_variable freed_;
  std::vector<std::unique_ptr<HttpConnection>> idle_;
  int available_;  // connections not leased (idle or not yet created)
};

}  // namespace stegnav::vlm::detail
