#include "palpate/core/input_error.hpp"

namespace palpate::core {
namespace {

// Appending (rather than chaining operator+ on temporaries) also keeps GCC 12
// from a false -Wrestrict warning (GCC bug 105329).
std::string join(std::string head, const std::string& message) {
  head.append(": ").append(message);
  return head;
}

}  // namespace

InputError::InputError(const std::string& source, const std::string& message)
    : std::runtime_error(join(source, message)) {}

InputError::InputError(const std::filesystem::path& file, int line, const std::string& message)
    : std::runtime_error(join(file.string().append(":").append(std::to_string(line)), message)) {}

InputError::InputError(const std::filesystem::path& file, const std::string& message)
    : std::runtime_error(join(file.string(), message)) {}

}  // namespace palpate::core
