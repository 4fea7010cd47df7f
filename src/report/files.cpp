#include "tremor/report/files.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace tremor {

namespace fs = std::filesystem;

namespace {

std::string unique_suffix() {
  std::random_device rd;
  std::ostringstream s;
  s << ::getpid() << "-" << std::hex << rd();
  return s.str();
}

// Holds an exclusive lock on `path` (created if missing) for as long as the descriptor is open;
// returns -1 when another process holds it. The holder unlinks the file before closing it (no lock
// file is left behind), so a lock taken on a file that has meanwhile been unlinked is no lock:
// after locking, the path must still name the locked file, or the lock is taken again.
int lock_exclusively(const fs::path& path) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0 && errno == ENOENT && attempt + 1 < 100) {
      // A failed run removes the folders it made (results/ of a first run) as this one starts in
      // them: make them again.
      std::error_code ec;
      fs::create_directories(path.parent_path().empty() ? fs::path(".") : path.parent_path(), ec);
      continue;
    }
    if (fd < 0) throw OutputError("cannot create the lock file " + path.string() + ": " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      ::close(fd);
      if (error == EWOULDBLOCK) return -1;
      throw OutputError("cannot lock " + path.string() + ": " + std::strerror(error));
    }
    struct stat held {}, named {};
    if (::fstat(fd, &held) == 0 && ::stat(path.c_str(), &named) == 0 && held.st_ino == named.st_ino && held.st_dev == named.st_dev)
      return fd;
    ::close(fd);  // the previous holder unlinked it between our open and our flock
  }
  throw OutputError("cannot lock " + path.string() + ": it keeps being replaced");
}

// Staging and set-aside folders of `target` left by a run that was killed (a signal, a crash in a
// library). Only a run holding the target's lock calls this, and every live writer holds it, so
// every such folder is stale.
void remove_stale_folders(const fs::path& parent, const std::string& target_name) {
  const std::string staging = "." + target_name + ".staging-", old = "." + target_name + ".old-";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(staging, 0) == 0 || name.rfind(old, 0) == 0) fs::remove_all(entry.path(), ec);
  }
}

}  // namespace

namespace {

// Writes straight into something that is not a regular file (a device such as /dev/full or
// /dev/stdout, a pipe): it cannot be replaced by a rename, and must not be, so its own write
// errors decide.
void write_in_place(const fs::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw OutputError("cannot write " + path.string() + ": " + std::strerror(errno));
  out << content;
  out.flush();
  if (!out) throw OutputError("cannot write " + path.string() + ": " + std::strerror(errno));
}

}  // namespace

void write_file_atomically(const fs::path& path, const std::string& content) {
  std::error_code ec;
  const fs::file_status existing = fs::status(path, ec);
  if (fs::is_directory(existing)) throw OutputError("cannot write " + path.string() + ": it is a folder");
  if (fs::exists(existing) && !fs::is_regular_file(existing)) return write_in_place(path, content);
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  fs::create_directories(dir, ec);
  const fs::path temp = dir / ("." + path.filename().string() + ".tmp-" + unique_suffix());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError("cannot write " + path.string() + ": " + std::strerror(errno));
    out << content;
    out.flush();
    if (!out) {
      const int error = errno;
      out.close();
      fs::remove(temp, ec);
      throw OutputError("cannot write " + path.string() + ": " + std::strerror(error) + " (disk full?)");
    }
  }
  fs::rename(temp, path, ec);
  if (ec) {
    const std::string reason = ec.message();
    fs::remove(temp, ec);
    throw OutputError("cannot move " + temp.string() + " to " + path.string() + ": " + reason);
  }
}

namespace {

// An input inside (or equal to) the target would be deleted by replacing the target.
void refuse_inputs_inside(const fs::path& target, const std::vector<fs::path>& inputs) {
  std::error_code ec;
  const fs::path t = fs::weakly_canonical(fs::absolute(target, ec), ec);
  for (const auto& input : inputs) {
    const fs::path i = fs::weakly_canonical(fs::absolute(input, ec), ec);
    const auto [tend, iend] = std::mismatch(t.begin(), t.end(), i.begin(), i.end());
    if (tend == t.end())
      throw OutputError("the results folder " + target.string() + " holds the run's input " + input.string() +
                        "; choose an --out outside the inputs' folders");
  }
}

// Replacing an existing target is allowed only for a results folder this tool wrote.
void refuse_foreign_target(const fs::path& target) {
  if (!fs::exists(target)) return;
  if (!fs::is_directory(target))
    throw OutputError(target.string() + " is a file, not a results folder; choose another --out");
  if (!fs::exists(target / results_marker_name))
    throw OutputError(target.string() + " exists and is not a results folder written by tremor (it has no " + results_marker_name +
                      "); remove it yourself or choose another --out");
}

}  // namespace

ResultsFolder::ResultsFolder(fs::path target, bool force, const std::vector<fs::path>& inputs) : target_(std::move(target)) {
  if (target_.filename().empty()) target_ = target_.parent_path();  // "results/x/" -> "results/x"
  refuse_inputs_inside(target_, inputs);
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  std::error_code ec;
  for (fs::path p = parent; !p.empty() && !fs::exists(fs::symlink_status(p, ec)); p = p.parent_path()) created_ = p;
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent)) {
    const std::string reason = ec ? ec.message() : "not a folder";
    remove_created();
    throw OutputError("cannot create the results folder " + target_.string() + ": " + parent.string() + ": " + reason);
  }
  // One writer per target at a time: the lock covers the existence check, the staging folder and
  // the final renames, so two runs with --force cannot interleave their moves.
  lock_path_ = parent / ("." + target_.filename().string() + ".lock");
  try {
    lock_fd_ = lock_exclusively(lock_path_);
  } catch (...) {
    remove_created();
    throw;
  }
  if (lock_fd_ < 0)
    throw OutputError("another tremor run is writing " + target_.string() + " (it holds " + lock_path_.string() +
                      "); wait for it to finish or choose another --out");
  try {
    if (fs::exists(target_) && !force) throw OutputError(target_.string() + " exists; choose another --out or pass --force to replace it");
    refuse_foreign_target(target_);
  } catch (...) {
    release_lock();
    remove_created();
    throw;
  }
  remove_stale_folders(parent, target_.filename().string());
  staging_ = parent / ("." + target_.filename().string() + ".staging-" + unique_suffix());
  fs::create_directories(staging_, ec);
  if (ec) {
    release_lock();
    remove_created();
    throw OutputError("cannot create " + staging_.string() + ": " + ec.message());
  }
  write(results_marker_name, "tremor results folder: replaced only by tremor's --force\n");
}

ResultsFolder::~ResultsFolder() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
  release_lock();
  if (!committed_) remove_created();
}

void ResultsFolder::remove_created() {
  if (created_.empty()) return;
  // Innermost first; fs::remove leaves a folder that is not empty (another run's results).
  std::error_code ec;
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  for (fs::path p = parent; !p.empty(); p = p.parent_path()) {
    if (!fs::remove(p, ec) || p == created_) break;
  }
  created_.clear();
}

void ResultsFolder::release_lock() {
  if (lock_fd_ < 0) return;
  ::unlink(lock_path_.c_str());  // while still holding it: see lock_exclusively
  ::close(lock_fd_);             // closing the descriptor releases the flock
  lock_fd_ = -1;
}

void ResultsFolder::write(const std::string& name, const std::string& content) const {
  try {
    write_file_atomically(staging_ / name, content);
  } catch (const OutputError& e) {
    // Name the file the user asked for: the staging folder is gone once the run fails.
    std::string message = e.what();
    const std::string staged = (staging_ / name).string();
    if (const auto at = message.find(staged); at != std::string::npos) message.replace(at, staged.size(), (target_ / name).string());
    throw OutputError(message);
  }
}

void ResultsFolder::commit() {
  std::error_code ec;
  fs::path old;
  if (fs::exists(target_)) {
    old = target_.parent_path() / ("." + target_.filename().string() + ".old-" + unique_suffix());
    fs::rename(target_, old, ec);
    if (ec) throw OutputError("cannot move the existing " + target_.string() + " aside: " + ec.message());
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    if (!old.empty()) fs::rename(old, target_, ec);
    throw OutputError("cannot move results into " + target_.string());
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

std::string format_number(double v, int digits) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string csv_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  auto cell = [](const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  std::string out;
  for (std::size_t i = 0; i < header.size(); ++i) out += (i ? "," : "") + cell(header[i]);
  out += "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) out += (i ? "," : "") + cell(r[i]);
    out += "\n";
  }
  return out;
}

}  // namespace tremor
