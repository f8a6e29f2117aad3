// Feeds arbitrary request datagrams to the UDP shell's request parser and dispatch (ShellServer::execute, as
// the shell thread calls it, no socket traffic). The first byte picks the path:
//   bits 0-1: 0 or 3 = a shell without a key, the bytes as sent; 1 = a keyed shell, the bytes as sent (so
//             "mac ..." envelopes are parsed and refused, unsigned requests need a MAC); 2 = a keyed shell,
//             the bytes signed with a valid MAC (past the check: the authenticated path)
//   bit 2: shell.allow_set; bit 3: the request comes from loopback.
// Invariants: every reply fits one datagram; an ERR reply is one line; on the keyed shell, bytes not signed
// by us never change the knowledge base; a request we signed is never refused for its MAC (replays aside);
// only `del` ever prints `KEY=<deleted>` (get and list never show a tombstone), and then KEY reads as absent
// and is not one the daemon owns (agent.boat1.speed here).
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include "daemon/request_mac.h"
#include "daemon/shell_commands.h"
#include "daemon/shell_server.h"
#include "fuzz/fuzz_input.h"

namespace {

using namespace flotilla;
using namespace flotilla::daemon;

RequestKey fuzz_key() {
  RequestKey k{};
  for (size_t i = 0; i < k.size(); ++i) k[i] = static_cast<uint8_t>(i + 1);
  return k;
}

// Writes the key file into a fresh temporary directory; returns its path.
std::string write_key_file() {
  char dir[] = "/tmp/fuzz_shell_XXXXXX";
  FLOTILLA_FUZZ_CHECK(::mkdtemp(dir) != nullptr);
  const std::string path = std::string(dir) + "/shell.key";
  FILE* f = std::fopen(path.c_str(), "wb");
  FLOTILLA_FUZZ_CHECK(f != nullptr);
  const RequestKey k = fuzz_key();
  FLOTILLA_FUZZ_CHECK(std::fwrite(k.data(), 1, k.size(), f) == k.size());
  std::fclose(f);
  FLOTILLA_FUZZ_CHECK(::chmod(path.c_str(), 0600) == 0);
  return path;
}

ShellHooks fuzz_hooks() {
  ShellHooks hooks;
  hooks.stats = [] { return std::string("loop.ticks=12\n"); };
  hooks.switch_algorithm = [](const std::string& name, const AlgorithmArgs&) {
    return name == "hold" ? Status() : Status::error("algorithm: unknown \"" + name + "\"");
  };
  hooks.owned_key = [](std::string_view key) {
    return key == "agent.boat1.speed" ? std::string("published every tick") : std::string();
  };
  return hooks;
}

struct Shells {
  kb::KnowledgeBase kb_plain{kb::writer_id_for("boat1")};
  kb::KnowledgeBase kb_keyed{kb::writer_id_for("boat1")};
  std::unique_ptr<ShellServer> plain, keyed;
  uint64_t signed_count = 0;

  Shells() {
    FLOTILLA_FUZZ_CHECK(::sodium_init() >= 0);
    ShellConfig cfg;
    FLOTILLA_FUZZ_CHECK(ShellServer::create(kb_plain, cfg, fuzz_hooks(), plain).ok());
    const std::string key_path = write_key_file();
    cfg.key_file = key_path;
    FLOTILLA_FUZZ_CHECK(ShellServer::create(kb_keyed, cfg, fuzz_hooks(), keyed).ok());
    ::unlink(key_path.c_str());
    ::rmdir(key_path.substr(0, key_path.rfind('/')).c_str());
  }
};

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ' || s.back() == '\t'))
    s.remove_suffix(1);
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  return s;
}

void check_reply(const std::string& reply) {
  FLOTILLA_FUZZ_CHECK(reply.size() <= kMaxShellDatagramBytes);
  if (reply.starts_with("ERR ")) {
    FLOTILLA_FUZZ_CHECK(reply.back() == '\n');
    FLOTILLA_FUZZ_CHECK(reply.find('\n') == reply.size() - 1);
  }
}

void check_deletion(std::string_view request, const std::string& reply, const kb::KnowledgeBase& kb) {
  // One line ending so: a value's text never ends in "<deleted>" (a key may, so look at the end only).
  constexpr std::string_view kMark = "=<deleted>\n";
  if (!reply.ends_with(kMark) || reply.find('\n') != reply.size() - 1) return;
  FLOTILLA_FUZZ_CHECK(trimmed(request).starts_with("del"));
  const std::string key = reply.substr(0, reply.size() - kMark.size());
  FLOTILLA_FUZZ_CHECK(!kb.get(key).has_value());
  FLOTILLA_FUZZ_CHECK(key != "agent.boat1.speed");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static Shells s;
  flotilla::fuzz::FuzzInput in(data, size);
  const uint8_t control = in.take_byte();
  const unsigned path = control & 3u;
  const bool allow_set = (control & 4u) != 0;
  const bool loopback = (control & 8u) != 0;
  const std::string_view request = in.rest_text();
  if (request.size() > kMaxShellDatagramBytes) return 0;  // the server drops these before parsing

  if (path == 1 || path == 2) {
    s.keyed->set_allow_set(allow_set);
    if (path == 1) {
      const uint64_t clock_before = s.kb_keyed.clock();
      const size_t size_before = s.kb_keyed.size();
      const std::string reply = s.keyed->execute(request, loopback, /* authenticated = */ false);
      check_reply(reply);
      check_deletion(request, reply, s.kb_keyed);
      FLOTILLA_FUZZ_CHECK(s.kb_keyed.clock() == clock_before && s.kb_keyed.size() == size_before);
    } else {
      // Distinct timestamps within the skew window, so a repeated request is not a replay at once.
      const int64_t stamp = unix_now_ms() - static_cast<int64_t>(s.signed_count++ % 20'000);
      const std::string text = sign_request(fuzz_key(), stamp, trimmed(request));
      const std::string reply = s.keyed->execute(text, loopback, /* authenticated = */ false);
      check_reply(reply);
      check_deletion(request, reply, s.kb_keyed);
      if (!trimmed(request).empty()) {
        FLOTILLA_FUZZ_CHECK(!reply.starts_with("ERR mac:") || reply.starts_with("ERR mac: replayed"));
      }
    }
  } else {
    s.plain->set_allow_set(allow_set);
    const std::string reply = s.plain->execute(request, loopback, /* authenticated = */ false);
    check_reply(reply);
    check_deletion(request, reply, s.kb_plain);
  }
  return 0;
}
