// Reading a user's input file whole, safely: regular files only (a device such as
// /dev/zero never ends, a FIFO blocks), and no more bytes than a limit, so a hostile or
// mistaken path is refused before it costs memory or time.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>

namespace snav::os {

/// The default limit on an input file's size: 16 MiB. A 1,024-room scene is 0.65 MB; parsing
/// YAML costs ~80 bytes of memory a byte, so 16 MiB (~25,000 rooms) already needs ~1.3 GB.
inline constexpr std::size_t kDefaultInputLimit = std::size_t{16} << 20;

/// A refused input file; the message names the file, what is wrong and the fix.
class InputFileError : public std::invalid_argument {
 public:
  /// what() is "path: reason"; an empty path (a bad setting) gives the reason alone.
  InputFileError(const std::string& path, const std::string& reason)
      : std::invalid_argument(path.empty() ? reason : path + ": " + reason),
        path_(path),
        reason_(reason) {}
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string path_, reason_;
};

/// The limit in force: SNAV_MAX_INPUT_MB (a whole number of MiB in [1, 65536]) when set,
/// else kDefaultInputLimit. Throws InputFileError on a malformed value.
std::size_t input_limit();

/// The file's bytes. `what` names the kind of file in messages ("scene", "URDF"). Throws
/// InputFileError when the path is missing, not a regular file, larger than `limit` or
/// unreadable; the message starts with the path.
std::string read_input_file(const std::string& path, const std::string& what,
                            std::size_t limit = input_limit());

/// While one lives, every file that read_input_file (or note_input) reads is remembered by
/// its device and inode, so that no output of the command replaces it: write_files_atomic
/// refuses an output that is an input read, a hard link or a symbolic link to one. A
/// command (the CLI's subcommand, a Python call) holds one; nested ones share the record.
class InputRecord {
 public:
  InputRecord();
  ~InputRecord();
  InputRecord(const InputRecord&) = delete;
  InputRecord& operator=(const InputRecord&) = delete;
};

/// Remembers `path` as read (for a reader that opens a file itself); nothing without a live
/// InputRecord or when the path does not exist.
void note_input(const std::string& path);
/// The path under which the file at `path` was read while the InputRecord lives, or nullopt
/// when it was not read (or does not exist).
std::optional<std::string> input_read_as(const std::string& path);

}  // namespace snav::os
