// ppconv — input errors. Every bad input is reported as one line that names the file and the
// field ("scene.toml: kernel.name: unknown kernel 'foo' (...)"); the CLI maps it to exit 2.
#pragma once
#include <stdexcept>
#include <string>

namespace ppconv {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& field, const std::string& what)
      : std::runtime_error(file + ": " + field + ": " + what), file_(file), field_(field) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_, field_;
};

}  // namespace ppconv
