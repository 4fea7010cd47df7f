// Safe output: files appear whole or not at all, and a results folder is replaced in one step.
#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace tremor {

/// Thrown when an output cannot be written (exit code 1 in the command line).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `content` to a temporary file beside `path`, then renames it over `path`, so a reader
/// never sees a half-written file and a failure leaves any previous file untouched.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

/// The hidden file that marks a folder as one this tool wrote (and so may replace with --force).
inline constexpr const char* results_marker_name = ".tremor-results";

/// A results folder under construction: everything is written into a hidden staging folder
/// beside the target, and commit() moves it into place. Without `force`, an existing target is
/// refused before anything is written; with it, the old folder is replaced only at commit().
/// A staging folder that is never committed is removed by the destructor, and with it the folders
/// the constructor created to hold the target (results/ of a first run), if they are empty.
///
/// One run at a time writes a target: the constructor takes an exclusive lock on the hidden file
/// `.NAME.lock` beside it (refused with OutputError while another run holds it) and keeps it until
/// destruction, which removes the file. Holding it, the constructor removes the staging and set-aside folders
/// (`.NAME.staging-*`, `.NAME.old-*`) that a run killed by a signal or a crash left behind.
class ResultsFolder {
 public:
  /// Refuses (OutputError) a target that is, or holds, one of `inputs` (the files the run read),
  /// and, even with `force`, an existing target that is a file or a folder without the marker.
  ResultsFolder(std::filesystem::path target, bool force, const std::vector<std::filesystem::path>& inputs = {});
  ~ResultsFolder();
  ResultsFolder(const ResultsFolder&) = delete;
  ResultsFolder& operator=(const ResultsFolder&) = delete;

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& staging() const { return staging_; }
  /// Path of a file inside the staging folder.
  std::filesystem::path file(const std::string& name) const { return staging_ / name; }
  void write(const std::string& name, const std::string& content) const;
  void commit();

 private:
  void release_lock();
  void remove_created();

  std::filesystem::path target_, staging_;
  std::filesystem::path created_;  ///< the outermost folder the constructor created for the target, if any
  bool committed_ = false;
  std::filesystem::path lock_path_;  ///< .NAME.lock beside the target, removed on release
  int lock_fd_ = -1;                 ///< descriptor holding the flock on it
};

/// CSV text of a table: a header row, then one row per entry of `rows` (numbers in %.17g unless
/// `digits` is given).
std::string csv_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
std::string format_number(double value, int significant_digits = 17);

}  // namespace tremor
