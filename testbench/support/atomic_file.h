// ppconv — files written through a temporary name and a rename, so that no partial file is left
// under the final name.
#pragma once
#include <string>

namespace ppconv {

// The temporary name for `path`: .NAME.tmpPID in the same folder (a rename stays in one file system).
// It is registered with support/interrupt.h (removed if the run is interrupted) until commit().
std::string temp_name(const std::string& path);
// Renames tmp to path; removes tmp and throws std::runtime_error when that fails.
void commit(const std::string& tmp, const std::string& path);
// Writes `content` to path atomically (temporary file + rename).
void write_text_atomic(const std::string& path, const std::string& content);
// Writes `content` to path's temporary name and returns that name (commit() publishes it).
std::string write_text_staged(const std::string& path, const std::string& content);
// Removes what earlier runs that ended without cleaning up (SIGKILL, a crash) left in `dir`: the
// temporaries .NAME.tmpPID and NAME.tmp-PID-N (a wave dump, with its .hier) of a process that no
// longer runs. Returns how many it removed.
int remove_stale_temporaries(const std::string& dir);

}  // namespace ppconv
