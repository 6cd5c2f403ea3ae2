#include "support/fault_server.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/image_io.hpp"
#include "stegnav/core/base64.hpp"
#include "stegnav/vlm/client.hpp"
#include "stegnav/vlm/message.hpp"
#include "stegnav/vlm/offline_reasoner.hpp"
#include "support/http_test_server.hpp"

namespace stegnav::test {
namespace {

using Clock = std::chrono::steady_clock;

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

// splitmix64: a well-mixed 64-bit value from any 64-bit input
std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double unit(std::uint64_t x) { return static_cast<double>(mix64(x) >> 11) * (1.0 / 9007199254740992.0); }

enum class Fault { none, server_error, rate_limited, slow, garbage, dropped, garbled, malformed, unauthorized };

struct Reply {
  int status = 200;
  std::string reason = "OK";
  std::vector<std::pair<std::string, std::string>> headers;
  std::string content_type = "application/json";
  std::string body;
  bool drop = false;
};

Reply error_body(int status, const std::string& reason, const std::string& message, const std::string& type) {
  Reply reply;
  reply.status = status;
  reply.reason = reason;
  reply.body = nlohmann::json({{"error", {{"message", message}, {"type", type}, {"param", nullptr}, {"code", nullptr}}}})
                   .dump();
  return reply;
}

// The body's messages as vlm::Message values (what the agent sent).
std::vector<vlm::Message> messages_of(const nlohmann::json& body) {
  std::vector<vlm::Message> messages;
  for (const nlohmann::json& m : body.at("messages")) {
    vlm::Message message;
    const std::string role = m.at("role").get<std::string>();
    if (role == "system") message.role = vlm::Role::system;
    else if (role == "user") message.role = vlm::Role::user;
    else if (role == "assistant") message.role = vlm::Role::assistant;
    else throw Error(cat("unknown role ", role));
    const nlohmann::json& content = m.at("content");
    if (content.is_string()) {
      message.parts.push_back(vlm::text_part(content.get<std::string>()));
    } else {
      for (const nlohmann::json& part : content) {
        const std::string type = part.at("type").get<std::string>();
        if (type == "text") {
          message.parts.push_back(vlm::text_part(part.at("text").get<std::string>()));
        } else if (type == "image_url") {
          const std::string url = part.at("image_url").at("url").get<std::string>();
          const size_t comma = url.find(',');
          if (url.rfind("data:image/", 0) != 0 || comma == std::string::npos ||
              url.compare(comma - 7, 7, ";base64") != 0) {
            throw Error("image_url is not a base64 data URL");
          }
          const std::vector<std::uint8_t> bytes = base64_decode(std::string_view(url).substr(comma + 1));
          message.parts.push_back(vlm::image_part(decode_rgb_image(bytes.data(), bytes.size(), "image_url")));
        } else {
          throw Error(cat("unknown content part type ", type));
        }
      }
    }
    messages.push_back(std::move(message));
  }
  return messages;
}

std::string text_of(const vlm::Message& message) {
  std::string text;
  for (const vlm::ContentPart& part : message.parts) {
    if (part.type == vlm::ContentPart::Type::text) text += part.text;
  }
  return text;
}

// The start of the client's re-ask message, up to its "{error}".
const std::string& reask_prefix() {
  static const std::string prefix = vlm::reask_template().substr(0, vlm::reask_template().find("{error}"));
  return prefix;
}

}  // namespace

struct FaultServer::Impl {
  FaultServerOptions options;
  vlm::OfflineReasoner reasoner;
  mutable std::mutex mutex;  // guards counts, forced_malformed and seen
  FaultCounts counts;
  std::atomic<int> arrivals{0};
  bool forced_malformed = false;
  std::set<Fault> sent;  // the kinds sent so far (every_kind_period)
  // per body hash: how often seen, and the faults in a row it has had
  std::map<std::uint64_t, std::pair<int, int>> seen;
  LoopbackListener listener;  // last: serves with the members above

  static vlm::OfflineReasonerConfig reasoner_config(const FaultServerOptions& options) {
    vlm::OfflineReasonerConfig config;
    config.seed = options.reasoner_seed;
    config.priors_path = options.priors_dir + "/reasoner.json";
    config.room_priors_path = options.priors_dir + "/room_categories.json";
    return config;
  }

  static vlm::ImageEncoding as_received() {
    vlm::ImageEncoding encoding;
    encoding.size_px = 0;  // the images arrive already resized by the client
    return encoding;
  }

  explicit Impl(FaultServerOptions o)
      : options(std::move(o)),
        reasoner(reasoner_config(options), as_received()),
        listener("fault server", [this](int fd) { serve(fd); }) {}

  std::string key_seen(const RecordedRequest& request) const {
    const auto header = request.headers.find("authorization");
    return header == request.headers.end() ? "(none)" : header->second;
  }

  // Chooses the fault of a request (under the lock) and counts what is known now.
  Fault choose(const RecordedRequest& request, int index, bool reask, bool after_garbled) {
    std::lock_guard<std::mutex> lock(mutex);
    const std::uint64_t key = fnv1a(request.body);
    auto& [occurrence, in_a_row] = seen[key];
    // a re-ask is counted once, on its first attempt (not again when retried)
    if (reask && in_a_row == 0) {
      ++counts.reasks;
      if (after_garbled) ++counts.reasks_after_garbled;
    }
    const std::uint64_t draw = options.seed * 0x9E3779B97F4A7C15ull ^ key ^ mix64(static_cast<std::uint64_t>(occurrence));
    ++occurrence;
    Fault fault = Fault::none;
    if (index == options.unauthorized_at) {
      fault = Fault::unauthorized;
    } else if (options.malformed_from >= 0 && index >= options.malformed_from && in_a_row == 0 && !forced_malformed) {
      fault = Fault::malformed;
      forced_malformed = true;
    } else if (in_a_row < options.max_consecutive_faults) {
      double u = unit(draw);
      const FaultMix& m = options.mix;
      const std::pair<double, Fault> table[] = {
          {m.server_error, Fault::server_error}, {m.rate_limited, Fault::rate_limited}, {m.slow, Fault::slow},
          {m.garbage, Fault::garbage},           {m.dropped, Fault::dropped},           {m.garbled, Fault::garbled},
          {m.malformed, Fault::malformed}};
      const bool scheduled = options.every_kind_period > 0 && in_a_row == 0 && index > 0 &&
                             index % options.every_kind_period == 0;
      for (const auto& [share, kind] : table) {
        if (scheduled && share > 0.0 && sent.count(kind) == 0) {
          fault = kind;
          u = 2.0;  // no draw
          break;
        }
      }
      for (const auto& [share, kind] : table) {
        if (u < share) {
          fault = kind;
          break;
        }
        u -= share;
      }
      // cut-off JSON fails the call: only where no retry of it would be lost
      if (fault == Fault::malformed && in_a_row > 0) fault = Fault::none;
      if (fault == Fault::none && reask && unit(draw ^ 0x5EA5C0DEull) < options.reask_garbled) fault = Fault::garbled;
      // with every_kind_period, the first re-ask is garbled too (so a call falls back in every run)
      if (fault == Fault::none && reask && options.every_kind_period > 0 && options.reask_garbled > 0.0 &&
          counts.garbled_on_reask == 0) {
        fault = Fault::garbled;
      }
    }
    in_a_row = fault == Fault::none ? 0 : in_a_row + 1;
    sent.insert(fault);
    switch (fault) {
      case Fault::server_error: ++counts.server_error; break;
      case Fault::rate_limited: ++counts.rate_limited; break;
      case Fault::slow: ++counts.slow; break;
      case Fault::garbage: ++counts.garbage; break;
      case Fault::garbled:
        ++counts.garbled;
        if (reask) ++counts.garbled_on_reask;
        break;
      case Fault::malformed: ++counts.malformed; break;
      case Fault::unauthorized: ++counts.unauthorized; break;
      case Fault::dropped:  // counted by the caller, who knows the connection
      case Fault::none: break;
    }
    return fault;
  }

  Reply answer(const nlohmann::json& body, const std::vector<vlm::Message>& messages) const {
    const std::string content = reasoner.answer(messages);
    // the offline reasoner's estimate: characters / 4, 255 an image
    size_t characters = 0;
    long images = 0;
    for (const vlm::Message& message : messages) {
      for (const vlm::ContentPart& part : message.parts) {
        if (part.type == vlm::ContentPart::Type::text) characters += part.text.size();
        else ++images;
      }
    }
    const long prompt_tokens = static_cast<long>((characters + 3) / 4) + images * vlm::OfflineReasoner::kImageTokens;
    const long completion_tokens = static_cast<long>((content.size() + 3) / 4);
    Reply reply;
    reply.body = chat_completion_body(content, prompt_tokens, completion_tokens, body.value("model", "unknown"));
    return reply;
  }

  // What to send for one request; `drop_kind` tells the caller to close.
  Reply handle(const RecordedRequest& request, int index, int on_connection, Clock::time_point read_at) {
    const bool auth_ok = !options.expected_api_key.empty() &&
                         key_seen(request) == "Bearer " + options.expected_api_key;
    nlohmann::json body;
    std::vector<vlm::Message> messages;
    std::optional<std::string> unreadable;
    try {
      body = nlohmann::json::parse(request.body);
      messages = messages_of(body);
      if (messages.empty()) throw Error("no messages");
    } catch (const std::exception& e) {
      unreadable = e.what();
    }
    // a re-ask: the rejected reply as an assistant message, then the re-ask text
    const bool reask = messages.size() >= 2 && messages.back().role == vlm::Role::user &&
                       messages[messages.size() - 2].role == vlm::Role::assistant &&
                       text_of(messages.back()).rfind(reask_prefix(), 0) == 0;
    {
      std::lock_guard<std::mutex> lock(mutex);
      ++counts.requests;
      if (!options.expected_api_key.empty()) ++(auth_ok ? counts.auth_ok : counts.auth_bad);
      if (unreadable) ++counts.unreadable;
    }
    if (unreadable) return error_body(400, "Bad Request", "cannot read the request: " + *unreadable, "invalid_request_error");
    const std::string echoed = options.echo_key_in_errors ? " (request authorised with " + key_seen(request) + ")" : "";
    const bool after_garbled =
        reask && std::find(garbled_texts().begin(), garbled_texts().end(), text_of(messages[messages.size() - 2])) !=
                     garbled_texts().end();
    switch (choose(request, index, reask, after_garbled)) {
      case Fault::server_error:
        return error_body(500, "Internal Server Error", "The server had an error while processing your request" + echoed,
                          "server_error");
      case Fault::rate_limited: {
        Reply reply = error_body(429, "Too Many Requests", "Rate limit reached for requests" + echoed, "requests");
        reply.headers.push_back({"Retry-After", "1"});
        return reply;
      }
      case Fault::garbage: {
        Reply reply;
        reply.status = 502;
        reply.reason = "Bad Gateway";
        reply.content_type = "text/html";
        reply.body = "<html><head><title>502 Bad Gateway</title></head><body><center><h1>502 Bad Gateway</h1>"
                     "</center><hr><center>nginx" + echoed + "</center></body></html>\r\n";
        return reply;
      }
      case Fault::dropped: {
        std::lock_guard<std::mutex> lock(mutex);
        ++(on_connection == 0 ? counts.dropped_fresh : counts.dropped_reused);
        Reply reply;
        reply.drop = true;
        return reply;
      }
      case Fault::garbled: {
        const std::vector<std::string>& garbled = garbled_texts();
        Reply reply;
        reply.body = chat_completion_body(garbled[static_cast<size_t>(index) % garbled.size()], 20, 12,
                                          body.value("model", "unknown"));
        return reply;
      }
      case Fault::malformed: {
        Reply reply;
        const std::string whole = chat_completion_body("Yes" + echoed, 20, 1, body.value("model", "unknown"));
        // Content-Length matches: a 200 of cut-off JSON; with an echoed key,
        // cut inside the content string just after it, so that the parser's
        // message quotes the key ("last read: ...")
        const size_t at = echoed.empty() ? std::string::npos : whole.find(echoed);
        reply.body = whole.substr(0, at == std::string::npos ? whole.size() / 2 : at + echoed.size() - 1);
        return reply;
      }
      case Fault::unauthorized:
        return error_body(401, "Unauthorized",
                          "Incorrect API key provided: " + key_seen(request).substr(std::min<size_t>(7, key_seen(request).size())) +
                              ". You can find your API key at https://platform.openai.com/account/api-keys.",
                          "invalid_request_error");
      case Fault::slow: {
        Reply reply;
        reply.drop = !listener.wait_unless_stopped(options.slow_ms);
        if (!reply.drop) reply = answer(body, messages);  // the client has given up by now
        return reply;
      }
      case Fault::none: break;
    }
    Reply reply = answer(body, messages);
    const double took = std::chrono::duration<double, std::milli>(Clock::now() - read_at).count();
    std::lock_guard<std::mutex> lock(mutex);
    ++(took > options.late_ms ? counts.late : counts.answered);
    if (took <= options.late_ms && took > 0.75 * options.late_ms) ++counts.near_late;
    counts.max_answer_ms = std::max(counts.max_answer_ms, took);
    counts.answer_ms_total += took;
    return reply;
  }

  void serve(int fd) {
    std::string buffer;
    for (int on_connection = 0; !listener.stopping(); ++on_connection) {
      RecordedRequest request;
      if (!read_http_request(fd, &buffer, &request)) break;
      const Clock::time_point read_at = Clock::now();
      const int index = arrivals++;  // arrival order, from 0
      Reply reply;
      try {
        reply = handle(request, index, on_connection, read_at);
      } catch (const std::exception& e) {
        reply = error_body(500, "Internal Server Error", cat("fault server threw: ", e.what()), "server_error");
      }
      if (reply.drop || listener.stopping()) break;
      const std::string head =
          http_response_head(reply.status, reply.reason, reply.content_type, reply.body.size(), reply.headers);
      if (!send_all(fd, head + reply.body)) break;
    }
  }
};

FaultServer::FaultServer(FaultServerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}

FaultServer::~FaultServer() { stop(); }

std::string FaultServer::base_url() const { return impl_->listener.base_url(); }

FaultCounts FaultServer::counts() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->counts;
}

const std::vector<std::string>& FaultServer::garbled_texts() {
  static const std::vector<std::string> texts = {
      "I am not sure what you are asking. Could you describe the scene again?",
      "Let me think about this step by step. The scene looks like a house.",
      "As an AI model I would need more information before deciding.",
  };
  return texts;
}

void FaultServer::stop() { impl_->listener.stop(); }

}  // namespace stegnav::test
