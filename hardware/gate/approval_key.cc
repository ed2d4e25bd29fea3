#include "hardware/gate/approval_key.h"

#include <fcntl.h>
#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/hmac.h>
#include <openssl/rand.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "core/common/error.h"

namespace gengrasp::hardware {
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kHexSize = 64;

std::string to_hex(const unsigned char* p, std::size_t n) {
  static const char* digits = "0123456789abcdef";
  std::string s(2 * n, '0');
  for (std::size_t i = 0; i < n; ++i) {
    s[2 * i] = digits[p[i] >> 4];
    s[2 * i + 1] = digits[p[i] & 15];
  }
  return s;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Writes a fresh key to a temporary file of mode 0600, then links it into place: link()
// fails when the key exists, so a second creator keeps the first one's key.
void create_key(const std::string& path) {
  const fs::path folder = fs::path(path).parent_path();
  if (!folder.empty() && !fs::exists(folder)) {
    fs::create_directories(folder);
    ::chmod(folder.c_str(), 0700);
  }
  unsigned char bytes[32];
  if (RAND_bytes(bytes, sizeof bytes) != 1) throw InputError(path, "no random bytes for a new approval key");
  const std::string text = to_hex(bytes, sizeof bytes) + "\n";
  const std::string tmp = path + ".new." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) throw InputError(tmp, std::string("cannot create the approval key: ") + std::strerror(errno));
  const bool written = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) && ::fsync(fd) == 0;
  ::close(fd);
  OPENSSL_cleanse(bytes, sizeof bytes);
  if (!written) {
    ::unlink(tmp.c_str());
    throw InputError(tmp, "cannot write the approval key");
  }
  const int linked = ::link(tmp.c_str(), path.c_str());
  const int link_errno = errno;
  ::unlink(tmp.c_str());
  if (linked != 0 && link_errno != EEXIST)
    throw InputError(path, std::string("cannot create the approval key: ") + std::strerror(link_errno));
}

}  // namespace

std::string default_approval_key_path() {
  if (const char* p = std::getenv("GENGRASP_APPROVAL_KEY"); p && *p) return p;
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) return (fs::path(x) / "gengrasp" / "approval.key").string();
  if (const char* h = std::getenv("HOME"); h && *h)
    return (fs::path(h) / ".config" / "gengrasp" / "approval.key").string();
  throw InputError("approval key", "none of GENGRASP_APPROVAL_KEY, XDG_CONFIG_HOME, HOME is set: give --key");
}

ApprovalKey load_approval_key(const std::string& path_in, bool create) {
  ApprovalKey key;
  key.path = path_in.empty() ? default_approval_key_path() : path_in;
  const std::string& path = key.path;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (!create)
      throw InputError(path, "no approval key on this machine (approve a grasp first; the gate never makes one)");
    create_key(path);
    if (::stat(path.c_str(), &st) != 0) throw InputError(path, "the approval key vanished after creation");
  }
  if (!S_ISREG(st.st_mode)) throw InputError(path, "the approval key is not a regular file");
  if ((st.st_mode & 077) != 0)
    throw InputError(path, "the approval key can be read or written by others (chmod 600 it, or remove it to make a new one)");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(path, std::string("cannot read the approval key: ") + std::strerror(errno));
  char buf[kHexSize + 2];
  const ssize_t n = ::read(fd, buf, sizeof buf);
  ::close(fd);
  std::size_t len = n > 0 ? static_cast<std::size_t>(n) : 0;
  while (len > 0 && (buf[len - 1] == '\n' || buf[len - 1] == '\r')) --len;
  if (len != kHexSize) throw InputError(path, "the approval key must be 64 hex digits");
  for (std::size_t i = 0; i < key.bytes.size(); ++i) {
    const int hi = hex_value(buf[2 * i]), lo = hex_value(buf[2 * i + 1]);
    if (hi < 0 || lo < 0) throw InputError(path, "the approval key must be 64 hex digits");
    key.bytes[i] = static_cast<unsigned char>(hi * 16 + lo);
  }
  OPENSSL_cleanse(buf, sizeof buf);
  return key;
}

std::string hmac_sha256_hex(const ApprovalKey& key, const std::string& message) {
  unsigned char mac[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  if (!HMAC(EVP_sha256(), key.bytes.data(), static_cast<int>(key.bytes.size()),
            reinterpret_cast<const unsigned char*>(message.data()), message.size(), mac, &size))
    throw InputError(key.path, "HMAC-SHA-256 failed");
  return to_hex(mac, size);
}

}  // namespace gengrasp::hardware
