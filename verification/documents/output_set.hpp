#pragma once
// A set of files that belongs together (a run's result.json, curve.csv, ae.csv, vtk/) replaced as
// one: a reader of the folder sees the complete old set or the complete new one, never a mix, even
// after a SIGKILL at any point; and a second rocksph process writing the same folder is refused.
//
// How: the folder is locked (flock on DIR/.rocksph.lock, held until the object goes) when the
// object is made, before any computation. The new files go into a staging folder created
// exclusively beside DIR (.NAME.rocksph-new.XXXXXX). commit() carries every entry of DIR that is
// not a member of the set into the staging folder (hard links; a copy where a link is refused),
// then swaps the two folders in one renameat2(RENAME_EXCHANGE) and removes the old one. Files in
// DIR outside the set survive; members not rewritten this time (e.g. vtk/ of an earlier run) are
// carried as they are. Leftovers of a killed process (staging folders beside DIR) are removed by
// the next OutputSet on DIR, under the lock.
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace rocksph {

// The exclusive lock of an output folder (created if missing). Throws InputError(option, "DIR is
// being written by another rocksph process (pid N)") when another process holds it, and
// InputError(option, "cannot write into DIR (why)") when the folder cannot be made or locked.
class OutputLock {
 public:
  OutputLock(const std::filesystem::path& dir, const char* option);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  static constexpr const char* file_name = ".rocksph.lock";

 private:
  int fd_ = -1;
};

// The output folder of an ensemble or a gate, made and locked before the first run:
// InputError(option, "cannot write into DIR (why)") when it cannot be made, or, with probe_write,
// when a file written into it atomically fails (a folder that takes no new file); then OutputLock's.
std::unique_ptr<OutputLock> lock_output_folder(const std::filesystem::path& dir, const char* option,
                                               bool probe_write = false);

class OutputSet {
 public:
  // Locks `dir` and creates the staging folder beside it. `members` are the names (files or
  // folders directly in DIR) that the new set replaces. `option` names the command-line option in
  // errors ("--out").
  OutputSet(const std::filesystem::path& dir, std::vector<std::string> members, const char* option = "--out");
  ~OutputSet();  // uncommitted: the staging folder is removed, DIR untouched
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // The target folder, absolute with symlinks resolved (a symlinked --out keeps its link).
  const std::filesystem::path& dir() const { return dir_; }
  // Where the new set's files go before commit().
  const std::filesystem::path& staging() const { return staging_; }
  // Writes staging()/name (name may hold sub-folders).
  void write(const std::string& name, std::string_view content) const;
  // Swaps the new set in. Throws std::runtime_error naming the folder when it cannot.
  void commit();

 private:
  bool created_dir_ = false;  // this command made DIR: removed again when nothing is committed
  std::filesystem::path dir_, staging_;
  std::vector<std::string> members_;
  OutputLock lock_;
  bool committed_ = false;
};

}  // namespace rocksph
