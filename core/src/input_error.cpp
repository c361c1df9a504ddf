#include "palpate/core/input_error.hpp"

namespace palpate::core {

InputError::InputError(const std::string& source, const std::string& message)
    : std::runtime_error(source + ": " + message) {}

InputError::InputError(const std::filesystem::path& file, int line, const std::string& message)
    : std::runtime_error(file.string() + ":" + std::to_string(line) + ": " + message) {}

InputError::InputError(const std::filesystem::path& file, const std::string& message)
    : std::runtime_error(file.string() + ": " + message) {}

}  // namespace palpate::core
