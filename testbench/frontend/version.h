// ppconv — the version and the git commit this build was configured from (`ppconv --version`,
// report.json's "run"). Both are baked in at configure time (version.cpp.in): a build configured
// from a tree with uncommitted changes says so ("-dirty"); re-run cmake to refresh the commit.
#pragma once

namespace ppconv {

const char* version();       // the project's version (CMakeLists.txt project(... VERSION))
const char* git_commit();    // the full commit hash, "-dirty" appended, or "unknown" (no git)

}  // namespace ppconv
