// Where sessions live on the board's storage:
//
//   <root>/session-000042/           a finished session (never modified again)
//   <root>/session-000043.partial/   the one being recorded, or one a power cut
//                                    or kill interrupted
//
// A session is recorded inside its ".partial" folder (files appended and
// flushed as it goes) and committed by writing summary.json atomically, syncing
// and renaming the folder: a folder without ".partial" is always complete. At
// start-up recover_interrupted() cuts any torn last line off every .csv of an
// interrupted session, gives it a summary saying it was recovered, and commits
// it, so nothing that reached the disk before the cut is lost. A .csv whose
// only line is torn keeps it as its header (completed with its newline), so
// a session cut off right after it began still has valid, header-only files.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "algo/core/status.hpp"

namespace stridecam {

struct RecoveredSession {
  std::string dir;              // the committed folder
  std::uint64_t csv_rows = 0;   // data rows kept (headers not counted), all .csv files
  std::uint64_t bytes_cut = 0;  // torn bytes removed
};

class SessionStore {
 public:
  static constexpr std::string_view kPartialSuffix = ".partial";
  static constexpr std::string_view kSummaryName = "summary.json";

  explicit SessionStore(std::string root_dir) : root_(std::move(root_dir)) {}

  // Creates the root folder and proves it writable.
  Status prepare() const;
  // Commits every interrupted session; `summary_of` writes the summary JSON of
  // a recovered folder (it may read the folder's files).
  Result<std::vector<RecoveredSession>> recover_interrupted(
      const std::function<std::string(const std::string& dir)>& summary_of) const;
  // Creates the next session's .partial folder and writes `config_text` into
  // its config.txt; returns the folder.
  Result<std::string> begin_session(std::string_view config_text) const;
  // Writes a named file of the open session atomically (model, config).
  Status write_file(const std::string& partial_dir, std::string_view name,
                    std::string_view text) const;
  // summary.json, sync, rename "<x>.partial" to "<x>", sync the root. Returns
  // the final folder.
  Result<std::string> commit_session(const std::string& partial_dir,
                                     std::string_view summary_json) const;
  // Finished sessions, oldest first.
  std::vector<std::string> committed_sessions() const;

  const std::string& root() const { return root_; }

 private:
  int next_sequence() const;
  std::string root_;
};

// Cuts a file back to just after its last '\n' (a record torn by a crash);
// returns the bytes removed.
Result<std::uint64_t> trim_torn_tail(const std::string& path);
// trim_torn_tail for a CSV with one header line: a file with no complete line
// is its header torn before its newline; the newline is added, not the header
// removed. Returns the bytes removed.
Result<std::uint64_t> trim_torn_csv(const std::string& path);
// Data rows of a CSV file with one header line.
std::uint64_t count_csv_rows(const std::string& path);
// fsync a folder so entries created or renamed in it survive a power cut.
Status sync_directory(const std::string& dir);

}  // namespace stridecam
