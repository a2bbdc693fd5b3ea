// Errors raised for bad user input: malformed vehicle, mesh or scenario files and invalid settings.
#pragma once

#include <stdexcept>
#include <string>

namespace avalon {

/// Bad input in a file. what() reads "file:line: field: message" so a user can go straight to it;
/// line is 0 when the problem is not tied to one line (a missing field, a file that cannot be
/// read).
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, std::string field, const std::string& message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
};

}  // namespace avalon
