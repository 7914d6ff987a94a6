#include "server/jobs/result_files.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/core/version.hpp"
#include "server/jobs/case_hash.hpp"
#include "server/json/case_json.hpp"

namespace flutterlab::jobs {
namespace fs = std::filesystem;

namespace {
[[noreturn]] void io_error(const std::string& what, const fs::path& p) {
  throw std::runtime_error("cannot " + what + " " + p.string() + ": " + std::strerror(errno));
}

void fsync_path(const fs::path& p, int flags) {
  const int fd = ::open(p.c_str(), flags);
  if (fd < 0) io_error("open", p);
  const int rc = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  errno = saved;
  if (rc != 0) io_error("fsync", p);
}

/// Writes and syncs the whole text into a new file; false with errno set on any failure.
bool write_whole(const fs::path& p, const std::string& text) {
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int saved = n < 0 ? errno : ENOSPC;
      ::close(fd);
      errno = saved;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int saved = errno;
    ::close(fd);
    errno = saved;
    return false;
  }
  return ::close(fd) == 0;
}

constexpr const char* tmp_marker = ".tmp.";
}  // namespace

std::string result_relative_path(const std::string& input_hash) {
  return "results/" + input_hash.substr(0, 2) + "/" + input_hash + ".json";
}

void write_file_atomically(const fs::path& path, const std::string& text) {
  static std::atomic<unsigned> counter{0};
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) throw std::runtime_error("cannot create " + path.parent_path().string() + ": " + ec.message());
  const fs::path tmp =
      path.string() + tmp_marker + std::to_string(::getpid()) + "." + std::to_string(counter++);
  if (!write_whole(tmp, text)) {
    const int saved = errno;
    fs::remove(tmp, ec);
    errno = saved;
    io_error("write", tmp);
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot rename the result into " + path.string() + ": " + ec.message());
  }
  fsync_path(path.parent_path(), O_RDONLY | O_DIRECTORY);
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

StoredFile write_result(const fs::path& data_dir, const std::string& input_hash, const std::string& text) {
  StoredFile f{result_relative_path(input_hash), sha256_hex(text)};
  write_file_atomically(data_dir / f.relative_path, text);
  return f;
}

std::string read_result(const fs::path& data_dir, const std::string& relative_path,
                        const std::optional<std::string>& sha256) {
  const fs::path p = data_dir / relative_path;
  std::ifstream in(p, std::ios::binary);
  if (!in) throw ResultLost("its file " + relative_path + " is missing");
  std::ostringstream s;
  s << in.rdbuf();
  if (!in.good() && !in.eof()) throw ResultLost("its file " + relative_path + " cannot be read");
  std::string text = s.str();
  if (sha256 && sha256_hex(text) != *sha256)
    throw ResultLost("its file " + relative_path + " was altered (" + std::to_string(text.size()) +
                     " bytes whose SHA-256 differs from the one recorded when it was written)");
  return text;
}

std::optional<store::ResultEntry> find_intact_result(store::JobStore& store, const fs::path& data_dir,
                                                     const std::string& input_hash) {
  std::optional<store::ResultEntry> entry = store.result_entry(input_hash);
  if (!entry) return std::nullopt;
  try {
    read_result(data_dir, entry->path, entry->sha256);
    return entry;
  } catch (const ResultLost& e) {
    store.forget_result(input_hash, e.what());
    set_aside_damaged(data_dir, entry->path);
    return std::nullopt;
  }
}

std::optional<StoredFile> find_unrecorded_result(const fs::path& data_dir, const std::string& input_hash) {
  const std::string relative = result_relative_path(input_hash);
  std::error_code ec;
  if (!fs::is_regular_file(data_dir / relative, ec)) return std::nullopt;
  try {
    std::string text = read_file(data_dir / relative);
    const nlohmann::json doc = nlohmann::json::parse(text);
    if (!doc.is_object() || doc.value("engine_version", std::string()) != engine_version ||
        !doc.contains("summary") ||
        input_hash_of(server::case_from_json(doc.at("case")).value()) != input_hash)
      return std::nullopt;
    return StoredFile{relative, sha256_hex(text)};
  } catch (const std::exception&) {  // not JSON, not a case of ours: computed again, and overwritten
    return std::nullopt;
  }
}

void set_aside_damaged(const fs::path& data_dir, const std::string& relative_path) {
  std::error_code ec;
  const fs::path p = data_dir / relative_path;
  if (fs::exists(p, ec)) fs::rename(p, fs::path(p) += ".damaged", ec);
}

int remove_orphaned_temporaries(const fs::path& data_dir) {
  int removed = 0;
  std::error_code ec;
  const fs::path results = data_dir / "results";
  if (!fs::is_directory(results, ec)) return 0;
  for (auto it = fs::recursive_directory_iterator(results, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const auto mark = name.find(tmp_marker);
    if (mark == std::string::npos || !it->is_regular_file(ec)) continue;
    // <result>.tmp.<pid>.<n>: left alone while that process runs (a worker of another process).
    const std::string rest = name.substr(mark + std::strlen(tmp_marker));
    const long pid = std::atol(rest.substr(0, rest.find('.')).c_str());
    if (pid > 0 && pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) == 0) continue;
    if (fs::remove(it->path(), ec)) ++removed;
  }
  return removed;
}

}  // namespace flutterlab::jobs
