#pragma once
// An OpenAI-compatible chat-completions server on 127.0.0.1 (ephemeral port)
// that answers like a real model and fails a seeded share of requests, for
// whole-run tests (`stegnav eval --vlm openai` against it).
//
// A request that is not faulted is answered by the project's offline reasoner
// on the messages the server received: the body is parsed back into
// vlm::Message values (texts, and images decoded from their data URLs), so
// the reply is a real answer the agent can act on.
//
// The fault of a request is chosen from (seed, hash of the body, how often
// that body has been seen), so it does not depend on the order requests
// arrive in, and a retry (the same body again) gets a fresh draw. At most
// `max_consecutive_faults` faults in a row hit one body, so a client with
// more retries than that never gives up, and every fault it retried is
// visible in its accounting.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>
#include <nlohmann/json.hpp>

namespace stegnav::test {

// Share of requests given each fault (drawn independently per request; the
// rest are answered normally).
struct FaultMix {
  double server_error = 0.0;  // 500 with an OpenAI error body (retried)
  double rate_limited = 0.0;  // 429 with Retry-After: 1 (retried after the wait, capped by the client)
  double slow = 0.0;          // the real answer, but only after slow_ms (past the client's timeout: retried)
  double garbage = 0.0;       // 502 with an HTML page instead of JSON (a proxy; retried)
  double dropped = 0.0;       // the connection closed without a byte (retried)
  double garbled = 0.0;       // 200, a valid envelope whose content follows no prompt's format (re-ask)
  double malformed = 0.0;     // 200 whose body is cut-off JSON (not retried: the call fails); only on a
                              // body's first attempt, so no retry is lost with the failed call
  double total() const { return server_error + rate_limited + slow + garbage + dropped + garbled + malformed; }
};

struct FaultServerOptions {
  std::uint64_t seed = 1;
  FaultMix mix;
  double reask_garbled = 0.0;       // extra chance that a re-ask (not otherwise faulted) gets garbled content
  int max_consecutive_faults = 2;   // then the body is answered normally
  int slow_ms = 2000;               // delay of a slow reply
  int late_ms = 1000;               // a normal reply that took longer than this counts as late
                                    // (the client has timed out: set to its timeout); one that
                                    // took more than 3/4 of it as near_late (it may have)
  std::string expected_api_key;     // when set, every request must carry "Authorization: Bearer <key>"
  bool echo_key_in_errors = false;  // error bodies (500, 502, malformed 200, 401) quote the key they got
  int unauthorized_at = -1;         // this request (0-based, arrival order) gets 401 invalid_api_key
  int malformed_from = -1;          // the first request from this one on that is a body's first
                                    // attempt gets the malformed fault (once), whatever the draw
  int every_kind_period = 0;        // when > 0, every period-th request (arrival order) that is a
                                    // body's first attempt gets a kind of the mix not sent yet,
                                    // whatever the draw: every kind with a share shows in a run of
                                    // period x kinds requests, whichever requests the agent makes;
                                    // and (with reask_garbled > 0) the first re-ask is garbled
  std::string priors_dir;           // configs/priors of the source tree (reasoner.json, room_categories.json)
  std::uint64_t reasoner_seed = 1;  // the offline reasoner's seed
};

struct FaultCounts {
  int requests = 0;          // every request read
  int answered = 0;          // 200 with the reasoner's reply, sent in time
  int late = 0;              // 200 with the reasoner's reply that took longer than late_ms
  int near_late = 0;         // ... that took between 3/4 of late_ms and late_ms (counted in answered)
  int server_error = 0;
  int rate_limited = 0;
  int slow = 0;
  int garbage = 0;
  int dropped_fresh = 0;     // dropped as the first request of its connection
  int dropped_reused = 0;    // dropped on a kept-alive connection (libcurl may resend it by itself)
  int garbled = 0;           // garbled replies, all
  int garbled_on_reask = 0;  // ... of which to a re-ask request (the client falls back)
  int malformed = 0;
  int unauthorized = 0;      // the scripted 401
  int reasks = 0;            // re-asks (requests carrying the client's re-ask message; retries not counted)
  int reasks_after_garbled = 0;  // ... whose rejected reply (the assistant message) was a garbled reply
  int auth_ok = 0;           // requests with the expected Authorization header
  int auth_bad = 0;          // requests without it (when expected_api_key is set)
  int unreadable = 0;        // bodies that could not be read back into messages (answered 400)
  double max_answer_ms = 0;  // longest time from reading a request to sending a normal reply
  double answer_ms_total = 0;

  // faults the client retries (network errors, 429 and 5xx)
  int retried_faults() const { return server_error + rate_limited + slow + garbage + dropped_fresh + dropped_reused; }
  // ... of which the client's accounting sees: libcurl itself sends a request
  // again, without telling, when a kept-alive connection closes before any
  // byte of the reply (see docs/hardening.md, "Faults in a whole run")
  int visible_retried_faults() const { return retried_faults() - dropped_reused; }
  int faults() const { return retried_faults() + garbled + malformed + unauthorized; }
  // 2xx replies with a readable envelope
  int completions() const { return answered + late + garbled; }
};

class FaultServer {
 public:
  // Reads the priors, binds 127.0.0.1 on a free port and starts serving;
  // throws stegnav::Error when it cannot.
  explicit FaultServer(FaultServerOptions options);
  ~FaultServer();
  FaultServer(const FaultServer&) = delete;
  FaultServer& operator=(const FaultServer&) = delete;

  // "http://127.0.0.1:<port>/v1"
  std::string base_url() const;
  FaultCounts counts() const;
  // The garbled contents the server sends (a reply that no parser accepts).
  static const std::vector<std::string>& garbled_texts();
  // Stops accepting, closes every connection and joins the threads (idempotent).
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stegnav::test
