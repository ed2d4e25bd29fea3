// The operator machine's secret that authenticates approval records (issue 19).
//
// An approval record carries record_mac = HMAC-SHA-256(key, the record without record_mac)
// (OpenSSL's libcrypto). Editing a record and recomputing its record_hash (FNV-1a, no secret)
// no longer makes it pass: the gate recomputes the MAC with the key and refuses a mismatch.
//
// The key is 32 random bytes, stored as 64 hex digits in a file only its owner may read
// (mode 0600), created on first use by `approve`:
//   $GENGRASP_APPROVAL_KEY, else $XDG_CONFIG_HOME/gengrasp/approval.key,
//   else $HOME/.config/gengrasp/approval.key.
// The gate never creates one (a machine that approved nothing executes nothing) and refuses
// a key file that others can read or write.
#pragma once

#include <array>
#include <string>

namespace gengrasp::hardware {

struct ApprovalKey {
  std::string path;
  std::array<unsigned char, 32> bytes{};
};

// Where the key lives when no path is given (above); throws InputError when no
// variable says where.
std::string default_approval_key_path();

// Reads the key at `path` (default_approval_key_path() when empty). With `create`, makes it
// (and its folder, mode 0700) when absent, atomically: two programs creating it at once end
// with one key. Throws InputError naming the file: absent (without create), readable or
// writable by group or others, or not 64 hex digits.
ApprovalKey load_approval_key(const std::string& path, bool create);

// HMAC-SHA-256 of `message` under `key`, as 64 lower-case hex digits.
std::string hmac_sha256_hex(const ApprovalKey& key, const std::string& message);

}  // namespace gengrasp::hardware
