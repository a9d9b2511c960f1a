#include "verification/documents/output_set.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <string>
#include <sys/file.h>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>

#include "solver/params.hpp"
#include "verification/documents/atomic_file.hpp"

namespace rocksph {

namespace fs = std::filesystem;

namespace {


// The prefix of every staging folder of `dir`, beside it: ".NAME.rocksph-".
std::string staging_prefix(const fs::path& dir) { return "." + dir.filename().string() + ".rocksph-"; }

// Makes the folder and returns it absolute with symlinks resolved: the swap must replace the real
// folder, not a symlink the user pointed --out through.
fs::path prepare_dir(const fs::path& dir, const char* option, bool& created) {
  std::error_code ec;
  created = !fs::exists(dir, ec);
  try {
    fs::create_directories(dir);
    fs::path real = fs::canonical(dir);
    if (!fs::is_directory(real)) throw std::runtime_error("not a folder");
    if (real == real.root_path()) throw std::runtime_error("the root folder cannot be swapped");
    return real;
  } catch (const std::exception& e) {
    throw InputError(option, "cannot write into " + dir.string() + " (" + e.what() + ")");
  }
}

// Carries `from` (an entry of the old folder) to `to` in the staging folder without touching the
// original: files as hard links (a copy where the file system refuses the link), folders entry by
// entry, symlinks as symlinks.
void carry(const fs::path& from, const fs::path& to) {
  const fs::file_status st = fs::symlink_status(from);
  if (fs::is_symlink(st)) {
    fs::create_symlink(fs::read_symlink(from), to);
  } else if (fs::is_directory(st)) {
    fs::create_directory(to, from);
    for (const auto& e : fs::directory_iterator(from)) carry(e.path(), to / e.path().filename());
  } else if (fs::is_regular_file(st)) {
    if (::link(from.c_str(), to.c_str()) != 0) fs::copy_file(from, to);
  }
  // A socket or fifo in an output folder is not data: it is not carried.
}

}  // namespace

OutputLock::OutputLock(const fs::path& dir, const char* option) {
  const fs::path file = dir / file_name;
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd_ < 0) throw InputError(option, "cannot write into " + dir.string() + " (" + file.string() + ": " + std::strerror(errno) + ")");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char buf[32] = {};
    const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
    const long pid = n > 0 ? std::strtol(buf, nullptr, 10) : 0;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw InputError(option, dir.string() + " is being written by another rocksph process" +
                                   (pid > 0 ? " (pid " + std::to_string(pid) + ")" : std::string()));
    throw InputError(option, "cannot lock " + file.string() + ": " + std::strerror(err));
  }
  // Who holds the lock, for the message of the process that is refused.
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    // The pid is only for the message; the lock holds without it.
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

OutputSet::OutputSet(const fs::path& dir, std::vector<std::string> members, const char* option)
    : dir_(prepare_dir(dir, option, created_dir_)), members_(std::move(members)), lock_(dir_, option) {
  const fs::path parent = dir_.parent_path();
  const std::string prefix = staging_prefix(dir_);
  // Under the lock no other process stages into DIR: what is beside it is left by a killed one.
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) == 0) {
      std::error_code rm;
      fs::remove_all(it->path(), rm);
    }
  }
  std::string tmpl = (parent / (prefix + "new.XXXXXX")).string();
  if (::mkdtemp(tmpl.data()) == nullptr)
    throw InputError(option, "cannot write into " + dir.string() + " (a staging folder beside it, in " +
                                 parent.string() + ": " + std::strerror(errno) + ")");
  staging_ = tmpl;
  // mkdtemp makes it 0700; the swapped-in folder keeps the mode DIR had.
  fs::permissions(staging_, fs::status(dir_).permissions(), ec);
}

OutputSet::~OutputSet() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  // A folder this failed command made holds only the lock: leave nothing behind.
  if (created_dir_) {
    bool only_lock = true;
    for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().filename() != OutputLock::file_name) only_lock = false;
    if (!ec && only_lock) {
      fs::remove(dir_ / OutputLock::file_name, ec);
      fs::remove(dir_, ec);
    }
  }
}

void OutputSet::write(const std::string& name, std::string_view content) const {
  write_file_atomic(staging_ / name, content);
}

void OutputSet::commit() {
  try {
    for (const auto& e : fs::directory_iterator(dir_)) {
      const std::string name = e.path().filename().string();
      bool member = false;
      for (const auto& m : members_) member = member || m == name;
      if (member) continue;
      const fs::path to = staging_ / name;
      if (fs::symlink_status(to).type() != fs::file_type::not_found) continue;  // staged anew
      carry(e.path(), to);
    }
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot carry the other files of " + dir_.string() + " over: " + e.what());
  }
  // The one step that replaces the set: both names always exist, each holding a complete folder.
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) != 0) {
    const int err = errno;
    if (err != EINVAL && err != ENOSYS)
      throw std::runtime_error("cannot swap " + staging_.string() + " into " + dir_.string() + ": " + std::strerror(err));
    // A file system without the exchange: two renames, DIR missing for an instant in between (the old
    // set stays beside it, and the next OutputSet on DIR finds it).
    const fs::path old = dir_.parent_path() / (staging_prefix(dir_) + "old." + std::to_string(::getpid()));
    std::error_code ec;
    fs::rename(dir_, old, ec);
    if (!ec) fs::rename(staging_, dir_, ec);
    if (ec) throw std::runtime_error("cannot move " + staging_.string() + " to " + dir_.string() + ": " + ec.message());
    staging_ = old;
  }
  committed_ = true;
  std::error_code ec;
  fs::remove_all(staging_, ec);  // the old set
}

std::unique_ptr<OutputLock> lock_output_folder(const fs::path& dir, const char* option, bool probe_write) {
  try {
    fs::create_directories(dir);
    if (probe_write) {
      const fs::path probe = dir / ".rocksph-write-probe";
      write_file_atomic(probe, "");
      fs::remove(probe);
    }
  } catch (const std::exception& e) {
    throw InputError(option, "cannot write into " + dir.string() + " (" + e.what() + ")");
  }
  return std::make_unique<OutputLock>(dir, option);
}

}  // namespace rocksph
