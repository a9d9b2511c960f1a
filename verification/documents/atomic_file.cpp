#include "verification/documents/atomic_file.hpp"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include "solver/params.hpp"

namespace rocksph {

namespace {

std::string errno_text(int err) { return std::strerror(err); }

// Creates a fresh temporary beside `path`, exclusively (O_CREAT | O_EXCL: never an existing file,
// never through a planted symlink, O_NOFOLLOW on top), under an unpredictable name
// PATH.tmp.<pid>.<random>. Returns the open descriptor; `tmp` gets the name.
int create_temporary(const std::filesystem::path& path, std::filesystem::path& tmp) {
  static thread_local std::mt19937_64 rng(std::random_device{}() ^
                                          static_cast<std::uint64_t>(
                                              std::chrono::steady_clock::now().time_since_epoch().count()));
  static const char digits[] = "0123456789abcdefghijklmnopqrstuvwxyz";
  int last = 0;
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string suffix = ".tmp." + std::to_string(::getpid()) + ".";
    std::uint64_t r = rng();
    for (int i = 0; i < 12; ++i, r /= 36) suffix += digits[r % 36];
    tmp = path;
    tmp += suffix;
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) return fd;
    last = errno;
    if (last != EEXIST) break;
  }
  throw std::runtime_error("cannot create a temporary file beside " + path.string() + ": " + errno_text(last));
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  namespace fs = std::filesystem;
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  fs::path tmp;
  const int fd = create_temporary(path, tmp);
  auto fail = [&](const std::string& what, int err) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw std::runtime_error(what + " " + tmp.string() + ": " + errno_text(err));
  };
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      fail("failed writing", err);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) fail("failed writing", errno);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot rename into " + path.string());
  }
}

void check_can_write_file(const std::filesystem::path& path, const char* field) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(field, path.string() + " is a folder, not a file");
  // The error of a path that does not exist yet is no error here (a bare "cal.json" was refused with
  // "No such file or directory").
  ec.clear();
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  if (ec) throw InputError(field, "cannot write " + path.string() + ": " + ec.message());
  fs::path tmp;
  try {
    ::close(create_temporary(path, tmp));
  } catch (const std::runtime_error& e) {
    throw InputError(field, "cannot write " + path.string() + " (" + e.what() + ")");
  }
  fs::remove(tmp, ec);
}

std::string read_file(const std::filesystem::path& path, const char* field, std::size_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(field, "cannot read " + path.string() + ": " + errno_text(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw InputError(field, "cannot read " + path.string() + ": is a directory");
    if (S_ISREG(st.st_mode) && static_cast<std::uintmax_t>(st.st_size) > max_bytes)
      throw InputError(field, "cannot read " + path.string() + ": larger than " + std::to_string(max_bytes) + " bytes");
  }
  std::string out;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(field, "cannot read " + path.string() + ": " + errno_text(errno));
    if (n == 0) break;
    if (out.size() + static_cast<std::size_t>(n) > max_bytes)
      throw InputError(field, "cannot read " + path.string() + ": larger than " + std::to_string(max_bytes) + " bytes");
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

}  // namespace rocksph
