#include "http_transport.hpp"

#include <curl/curl.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <mutex>

#include "stegnav/core/error.hpp"
#include "stegnav/core/version.hpp"
#include "stegnav/vlm/retry_policy.hpp"
#include "reply_text.hpp"

namespace stegnav::vlm::detail {
namespace {

// curl_global_init is not thread safe: run it once, before the first handle.
void init_curl_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (curl_global_init(CURL_GLOBAL_DEFAULT) != CURLE_OK) throw Error("libcurl: global init failed");
  });
}

size_t append_body(char* data, size_t size, size_t count, void* user) {
  static_cast<std::string*>(user)->append(data, size * count);
  return size * count;
}

struct HeaderState {
  std::optional<double> retry_after_ms;     // from "Retry-After"
  std::optional<double> retry_after_ms_hdr;  // from "retry-after-ms" (preferred)
};

// Reads the two retry headers; a new status line (after a 100 Continue or a
// redirect) starts over.
size_t read_header(char* data, size_t size, size_t count, void* user) {
  auto* state = static_cast<HeaderState*>(user);
  const std::string line(data, size * count);
  if (line.rfind("HTTP/", 0) == 0) *state = HeaderState{};
  const size_t colon = line.find(':');
  if (colon == std::string::npos) return size * count;
  const std::string name = lower(line.substr(0, colon));
  const std::string value = line.substr(colon + 1);
  if (name == "retry-after-ms") state->retry_after_ms_hdr = parse_retry_after_ms_header(value);
  if (name == "retry-after") {
    const double now_s = std::chrono::duration<double>(
        std::chrono::system_clock::now().time_since_epoch()).count();
    std::string trimmed = value;
    trimmed.erase(0, trimmed.find_first_not_of(" \t"));
    trimmed.erase(trimmed.find_last_not_of(" \t\r\n") + 1);
    state->retry_after_ms = parse_retry_after_ms(trimmed, now_s);
  }
  return size * count;
}

}  // namespace

HttpConnection::HttpConnection() {
  init_curl_once();
  curl_ = curl_easy_init();
  if (curl_ == nullptr) throw Error("libcurl: cannot create a handle");
}

HttpConnection::~HttpConnection() { curl_easy_cleanup(static_cast<CURL*>(curl_)); }

HttpResponse HttpConnection::post(const std::string& url, const std::vector<std::string>& headers,
                                  const std::string& body, const HttpTimeouts& timeouts) {
  CURL* curl = static_cast<CURL*>(curl_);
  // reset clears the options of the last request but keeps its connection
  curl_easy_reset(curl);
  curl_slist* header_list = nullptr;
  for (const std::string& header : headers) header_list = curl_slist_append(header_list, header.c_str());
  // no "Expect: 100-continue" round trip before large bodies
  header_list = curl_slist_append(header_list, "Expect:");

  HttpResponse response;
  HeaderState header_state;
  char error_buffer[CURL_ERROR_SIZE] = {0};
  const std::string user_agent = "stegnav/" + version_string();
  curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
  curl_easy_setopt(curl, CURLOPT_POST, 1L);
  curl_easy_setopt(curl, CURLOPT_POSTFIELDS, body.data());
  curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body.size()));
  curl_easy_setopt(curl, CURLOPT_HTTPHEADER, header_list);
  curl_easy_setopt(curl, CURLOPT_USERAGENT, user_agent.c_str());
  curl_easy_setopt(curl, CURLOPT_ACCEPT_ENCODING, "");  // whatever libcurl can decode
  curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);         // timeouts without SIGALRM (threads)
  curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS, timeouts.connect_ms);
  curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, timeouts.total_ms);
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, append_body);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &response.body);
  curl_easy_setopt(curl, CURLOPT_HEADERFUNCTION, read_header);
  curl_easy_setopt(curl, CURLOPT_HEADERDATA, &header_state);
  curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, error_buffer);

  const CURLcode code = curl_easy_perform(curl);
  curl_slist_free_all(header_list);
  if (code != CURLE_OK) {
    response.network_error = error_buffer[0] != 0 ? error_buffer : curl_easy_strerror(code);
    response.status = 0;
    return response;
  }
  curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &response.status);
  response.retry_after_ms = header_state.retry_after_ms_hdr ? header_state.retry_after_ms_hdr
                                                            : header_state.retry_after_ms;
  return response;
}

ConnectionPool::ConnectionPool(int size) : available_(size) {
  STEGNAV_CHECK(size >= 1, "ConnectionPool: size must be >= 1");
}

ConnectionPool::Lease::Lease(ConnectionPool* pool, std::unique_ptr<HttpConnection> connection)
    : pool_(pool), connection_(std::move(connection)) {}

ConnectionPool::Lease::~Lease() {
  if (connection_) pool_->release(std::move(connection_));
}

ConnectionPool::Lease ConnectionPool::acquire() {
  std::unique_lock<std::mutex> lock(mutex_);
  freed_.wait(lock, [this] { return available_ > 0; });
  --available_;
  if (!idle_.empty()) {
    std::unique_ptr<HttpConnection> connection = std::move(idle_.back());
    idle_.pop_back();
    return Lease(this, std::move(connection));
  }
  lock.unlock();
  // a new handle is created outside the lock; on failure the slot is given back
  try {
    return Lease(this, std::make_unique<HttpConnection>());
  } catch (...) {
    std::lock_guard<std::mutex> relock(mutex_);
    ++available_;
    freed_.notify_one();
    throw;
  }
}

void ConnectionPool::release(std::unique_ptr<HttpConnection> connection) {
  std::lock_guard<std::mutex> lock(mutex_);
  idle_.push_back(std::move(connection));
  ++available_;
  freed_.notify_one();
}

}  // namespace stegnav::vlm::detail
