#pragma once
// Typed errors of the engine. InputError means the caller gave something unusable (a file,
// a size, a parameter) and its message says what and how to fix it; the CLI maps it to exit
// code 2. Everything else that escapes is an internal error (exit code 1).

#include <stdexcept>
#include <string>

namespace vigil {

// Bad input from a user or a file: wrong sizes, unknown names, unreadable files.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// A file or folder could not be written (permissions, full disk).
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& message) : std::runtime_error(message) {}
};

// Throws InputError(message) unless condition holds. For checks on user-supplied values.
void checkInput(bool condition, const std::string& message);

// "1280×960": the size of an image as people write it in messages.
std::string sizeToString(int width, int height);

}  // namespace vigil
