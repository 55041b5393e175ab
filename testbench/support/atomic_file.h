// ppconv — files written through a temporary name and a rename, so that no partial file is left
// under the final name.
#pragma once
#include <string>

namespace ppconv {

// The temporary name for `path`: .NAME.tmpPID in the same folder (a rename stays in one file system).
std::string temp_name(const std::string& path);
// Renames tmp to path; removes tmp and throws std::runtime_error when that fails.
void commit(const std::string& tmp, const std::string& path);
// Writes `content` to path atomically (temporary file + rename).
void write_text_atomic(const std::string& path, const std::string& content);

}  // namespace ppconv
