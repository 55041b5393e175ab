// ppconv — one simulation in a child process of its own: SystemC elaborates once per process, so
// the tables, the tests and the benchmarks run each elaboration in a fork and take its JSON back.
#pragma once
#include <functional>

#include <nlohmann/json.hpp>

namespace ppconv {

// Runs f() in a forked child and returns its JSON (throws std::runtime_error if the child fails,
// with the child's message). PPCONV_NO_FORK=1 runs f() in this process (for a debugger).
nlohmann::json in_child(const std::function<nlohmann::json()>& f);

}  // namespace ppconv
