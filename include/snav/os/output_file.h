// Where a command writes, checked in one place before any work, and written so that a
// reader never sees half a file: every output goes to a temporary file of its own (unnamed
// while it is written, so a killed command leaves nothing behind), then is renamed over
// the target. Outputs go to regular files and folders only: a path that is a device, a FIFO
// or a folder is refused, never replaced; an output that is one of the command's inputs
// (the same file, a hard link or a symbolic link to it) is refused, never overwritten.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace snav::os {

/// An output path that cannot be written; the message names it and the fix. The CLI
/// reports it as bad usage (exit 2).
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& what) : std::runtime_error(what) {}
};

/// A folder a command writes into, and what it writes there: paths relative to it, a
/// path ending in "/*" for a folder of the command's own whose files it names itself
/// (frames/*, report/media/*).
struct OutputFolder {
  std::string dir;
  std::vector<std::string> writes;
  OutputFolder(std::string d, std::vector<std::string> w = {})  // NOLINT: a folder is its name
      : dir(std::move(d)), writes(std::move(w)) {}
};

/// Every file and folder a command reads and writes: the one description that
/// check_outputs() judges.
struct CommandFiles {
  /// Files (and folders, such as a campaign's shards) the command reads, including the
  /// files its inputs name (a map's image, a scene's doorways file, a suite's scenes).
  std::vector<std::string> inputs;
  std::vector<std::string> outputs;  // files it writes
  std::vector<OutputFolder> output_folders;
};

/// Throws OutputError, before anything is written, when an output file exists and is not
/// a regular file (a folder, a device, a FIFO), a file stands where one of its folders
/// should be, the nearest folder that exists cannot be written, or a name is too long for
/// the file system; an output folder exists and is not a folder; two outputs name one file;
/// an output (file or folder) is one of the inputs, a hard link to one or a symbolic link to
/// one (or a file the command has read, os::InputRecord); a folder of the command's own
/// within an output folder is a symbolic link; or an input or another output lies in an
/// output folder where the command writes.
void check_outputs(const CommandFiles& files);

/// Throws OutputError when `path` cannot be an output file (as check_outputs does for one).
void check_output_file(const std::string& path);
/// Throws OutputError when `dir` exists and is not a folder.
void check_output_folder(const std::string& dir);

/// Creates `dir` and its parents; throws OutputError when a part of it is a file or cannot
/// be created.
void make_folder(const std::string& dir);

/// Whether an output may replace a file the command has read (os::InputRecord): only an
/// update in place, such as a baseline rewritten from itself, may.
enum class InPlace { Refused, Allowed };

/// Writes every (path, contents) pair, all or none: each file is written to a temporary
/// file first, and only when every one has been written are they renamed into place. Throws
/// OutputError naming the path that failed (its folder cannot be made, it is not a regular
/// file, it is a file the command read, the disk is full), having written none; no
/// temporary file is left behind, on any exit path.
void write_files_atomic(const std::vector<std::pair<std::string, std::string>>& files,
                        InPlace in_place = InPlace::Refused);
class TempFile;

/// An output that another program writes (ffmpeg's video): a temporary file beside `path`,
/// unnamed where the file system allows, which the program opens at temporary() and fills;
/// commit() names it and renames it over `path`. Destroyed before that (or the command
/// stopped by a signal), it leaves nothing behind.
class PendingFile {
 public:
  /// Throws OutputError when `path` cannot be an output or the file cannot be created.
  explicit PendingFile(const std::string& path);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;
  /// The path the program is to write (/proc/PID/fd/N of an unnamed file, or a hidden name).
  std::string temporary() const;
  /// Renames the written file over the target; throws OutputError when it cannot.
  void commit();

 private:
  std::unique_ptr<TempFile> file_;
};

/// A log that grows a line at a time (a campaign's results): each line lands whole at the
/// end (O_APPEND, one write), durable once append() returns when `sync`. Never opened
/// through a symbolic link.
class LineAppender {
 public:
  enum class Start { Append, Empty };
  /// Throws OutputError when the file cannot be opened.
  explicit LineAppender(const std::string& path, Start start = Start::Append, bool sync = true);
  ~LineAppender();
  LineAppender(const LineAppender&) = delete;
  LineAppender& operator=(const LineAppender&) = delete;
  /// Writes `line` (with its newline); throws OutputError on failure.
  void append(const std::string& line);

 private:
  std::string path_;
  int fd_ = -1;
  bool sync_;
};

/// One file, as write_files_atomic writes it.
void write_file_atomic(const std::string& path, const std::string& contents,
                       InPlace in_place = InPlace::Refused);

}  // namespace snav::os
