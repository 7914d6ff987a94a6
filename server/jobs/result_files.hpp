#pragma once
// Result files under the data folder: results/<hash[0:2]>/<hash>.json. Written once, atomically:
// a temporary file, fsync, rename, fsync of the folder; only then is the database row committed,
// so a crash leaves either no result or a whole one. A write that fails (no
// space, no permission) removes its temporary file. Each result's SHA-256 goes into its row and is
// checked on every read: a file that is missing or altered is never served (ResultLost).
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "server/store/job_store.hpp"

namespace flutterlab::jobs {

/// A stored result that can no longer be read as it was written; what() says why.
class ResultLost : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A computed result that could not be written (a full disk) for as long as the executor tried.
class StorageFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The path of a hash's result, relative to the data folder.
std::string result_relative_path(const std::string& input_hash);

/// Writes `text` to `path` atomically. Throws std::runtime_error naming the system's reason on an
/// I/O error, after removing the temporary file.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

/// The whole file; throws std::runtime_error when it cannot be read.
std::string read_file(const std::filesystem::path& path);

struct StoredFile {
  std::string relative_path;  // to the data folder
  std::string sha256;
};

/// Writes the result document of `input_hash` (write_file_atomically) and returns where and its SHA-256.
StoredFile write_result(const std::filesystem::path& data_dir, const std::string& input_hash,
                        const std::string& text);

/// The result at `relative_path`, checked against `sha256` when one is recorded. Throws ResultLost.
std::string read_result(const std::filesystem::path& data_dir, const std::string& relative_path,
                        const std::optional<std::string>& sha256);

/// The cached result of `input_hash` when its file is whole; a damaged or missing one is dropped
/// from the cache (so the case is computed again; set_aside_damaged) and nullopt returned.
std::optional<store::ResultEntry> find_intact_result(store::JobStore& store,
                                                     const std::filesystem::path& data_dir,
                                                     const std::string& input_hash);

/// A result file of `input_hash` written but never recorded: the store did not take the job's row
/// (or the process stopped between the two). Found when it is a whole result document of this
/// engine whose case has this hash, so the job that runs it again takes it instead of computing;
/// nullopt otherwise. Returns where it is and its SHA-256.
std::optional<StoredFile> find_unrecorded_result(const std::filesystem::path& data_dir,
                                                 const std::string& input_hash);

/// Moves a result file found damaged to `<file>.damaged`, kept for a person to look at and never
/// taken by find_unrecorded_result. Nothing happens when it is missing.
void set_aside_damaged(const std::filesystem::path& data_dir, const std::string& relative_path);

/// Removes temporary files of result writes that no running process owns (a crash or a failed
/// write left them). Returns how many.
int remove_orphaned_temporaries(const std::filesystem::path& data_dir);

}  // namespace flutterlab::jobs
