#pragma once
// stride::files — the one place stride touches the file system: the whole-file read with a size bound, and the
// atomic file writer every output goes through (the scene writers, the world writer path, the CLI).
//
// Failures are Errors of kind io whose message names the path ("PATH: cannot ..."), except a file over the
// read bound, which is the caller's data being wrong (invalid_argument).

#include <cstddef>
#include <string>
#include <string_view>

#include "stride/result.hpp"

namespace stride::files {

// The whole file at `path` as bytes. `what` names the file in messages ("world file"). Fails (io) when
// it cannot be opened or read ("PATH: cannot open the world file (No such file or directory)"), and
// (invalid_argument) when it holds more than `max_bytes` ("PATH: the file is larger than N bytes, the most a
// world file may be"); reading stops at the bound, so a huge file or a device costs at most that much.
Result<std::string> read_file(const std::string& path, std::size_t max_bytes, const std::string& what);

// Writes `bytes` to `path` so that no reader ever sees half a file: a fresh temporary file beside `path`
// (same directory, so the rename is atomic), written whole, flushed to the disk (fsync), given the permissions
// a new file would have, then renamed over `path`. On any failure the temporary file is removed, nothing is
// left at `path` and an existing file there stays as it was.
Status write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace stride::files
