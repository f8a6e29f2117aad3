// The fleet's shared gossip key: 32 raw bytes in a file only its owner can read, and how to make one.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "kb/status.h"

namespace flotilla::kb {

/// Bytes of a gossip key (crypto_auth_hmacsha256_KEYBYTES).
inline constexpr size_t kGossipKeyBytes = 32;

/// An HMAC-SHA256 key shared by every agent of a fleet.
using GossipKey = std::array<uint8_t, kGossipKeyBytes>;

/// Reads the key from `path`. Refuses (with a message naming the path, the value found and the rule) a file
/// that is missing, not a regular file, has a mode other than 0600 or 0400 (read-only, as ssh keys and
/// systemd credentials are), is owned by another user than this process's (effective) one, or is not
/// exactly 32 bytes long. On error `out` is unchanged.
[[nodiscard]] Status load_key_file(const std::string& path, GossipKey& out);

/// Writes a new random key (libsodium randombytes_buf) to `path`, a file that must not exist yet: mode 0600,
/// owned by this process's user, fsynced with its folder before returning. Never overwrites a file (a fleet
/// key replaced by mistake cuts the vehicle off). On error no file is left behind and the message names the
/// path and the reason. @see load_key_file, which accepts what this writes.
[[nodiscard]] Status write_new_key_file(const std::string& path);

}  // namespace flotilla::kb
