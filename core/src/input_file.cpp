#include "palpate/core/input_file.hpp"

#include "palpate/core/input_error.hpp"

namespace palpate::core {

void require_input_file(const std::filesystem::path& file, const std::string& kind) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(file, ec);
  if (status.type() == std::filesystem::file_type::not_found || status.type() == std::filesystem::file_type::none)
    throw InputError(file, "no such file");
  if (status.type() == std::filesystem::file_type::directory)
    throw InputError(file, "is a directory, not a " + kind + " file");
  if (status.type() != std::filesystem::file_type::regular) throw InputError(file, "not a regular file");
}

}  // namespace palpate::core
