#pragma once
// An environment variable set for the life of the object and restored (or unset again) after,
// for tests that make the environment they check, e.g. a $HOME of their own: the results
// folder refuses $HOME, and a child process started meanwhile inherits the value.
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>

namespace wbtune::test_support {

class ScopedEnv {
 public:
  ScopedEnv(std::string name, const std::string& value) : name_(std::move(name)) {
    if (const char* old = std::getenv(name_.c_str())) saved_ = old;
    setenv(name_.c_str(), value.c_str(), 1);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;
  ~ScopedEnv() {
    if (saved_) setenv(name_.c_str(), saved_->c_str(), 1); else unsetenv(name_.c_str());
  }

 private:
  std::string name_;
  std::optional<std::string> saved_;
};

}  // namespace wbtune::test_support
