#pragma once
// Outputs are written to a temporary file beside the target and renamed over
// it only once complete, so a failed or interrupted write never leaves a
// half-written file under the final name.

#include <filesystem>
#include <functional>
#include <ostream>

namespace palpate::core {

/// Throws the InputError replace_atomically would throw for `target` before
/// writing anything (its directory missing, no file name, a directory in its
/// place), so that a command checks every output before its work starts.
void check_output_file(const std::filesystem::path& target);

/// Calls write(tmp) with a temporary path in the directory of `target`, then
/// renames tmp to target. If write throws, tmp is removed and the exception
/// propagates. Throws InputError when the directory does not exist.
void replace_atomically(const std::filesystem::path& target,
                        const std::function<void(const std::filesystem::path& tmp)>& write);

/// Same, for writers that produce a stream (binary mode).
void write_file_atomically(const std::filesystem::path& target,
                           const std::function<void(std::ostream&)>& write);

}  // namespace palpate::core
