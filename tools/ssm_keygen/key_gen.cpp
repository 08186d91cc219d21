#include "key_gen.hpp"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "ssm/core/base/key_file.hpp"

namespace ssm::keygen {

core::AuthKey random_key() {
  // sodium_init is idempotent; randombytes works without it on Linux, but
  // it makes sure the generator is seeded from the kernel.
  if (sodium_init() < 0) throw std::runtime_error("libsodium cannot be initialised");
  core::AuthKey key{};
  randombytes_buf(key.data(), key.size());
  return key;
}

namespace {

std::string errno_text(const std::filesystem::path& file, const char* what) {
  return "key file '" + file.string() + "': " + what + ": " + std::strerror(errno);
}

// Creates `file` (must not exist) with mode 0600 and writes the line.
std::optional<std::string> create_exclusive(const std::filesystem::path& file, const std::string& line) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    if (errno == EEXIST) return "key file '" + file.string() + "' exists; refusing to overwrite it (--force replaces it)";
    return errno_text(file, "cannot create");
  }
  // The umask can only remove bits; 0600 is what we want in any case, but a
  // fchmod makes the mode exact whatever the umask.
  std::optional<std::string> error;
  if (::fchmod(fd, 0600) != 0) error = errno_text(file, "cannot chmod 600");
  std::size_t done = 0;
  while (!error && done < line.size()) {
    const ssize_t n = ::write(fd, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) error = errno_text(file, "cannot write");
    else done += static_cast<std::size_t>(n);
  }
  if (!error && ::fsync(fd) != 0) error = errno_text(file, "cannot sync");
  if (::close(fd) != 0 && !error) error = errno_text(file, "cannot close");
  if (error) ::unlink(file.c_str());
  return error;
}

}  // namespace

std::optional<std::string> write_key_file(const std::filesystem::path& file, const core::AuthKey& key, bool force) {
  const std::string line = core::format_key_hex(key) + "\n";
  if (!force) return create_exclusive(file, line);
  // --force: a fresh owner-only file beside it, renamed over the old one, so
  // the key file is never half-written nor briefly readable by others.
  std::filesystem::path tmp = file;
  tmp += ".tmp." + std::to_string(::getpid());
  ::unlink(tmp.c_str());  // a leftover of an interrupted run of ours
  if (auto error = create_exclusive(tmp, line)) return error;
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    auto error = errno_text(file, "cannot replace");
    ::unlink(tmp.c_str());
    return error;
  }
  return std::nullopt;
}

}  // namespace ssm::keygen
