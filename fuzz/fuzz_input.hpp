#pragma once
// What every fuzz target shares: multi-file inputs, a scratch directory, and the rule that an
// input may only be answered by a tsd::Error of a bad-input kind (anything else is a bug).

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace tsd::fuzz {

/// The line that separates the files of one input (model.json, then weights.safetensors, …).
inline constexpr std::string_view kSeparator = "\n--8<--\n";

/// The input's files: split at kSeparator, at most `max_parts` (the last keeps any further
/// separators); missing ones are empty.
std::vector<std::string> split_parts(const std::uint8_t* data, std::size_t size,
                                     std::size_t max_parts);

/// Writes `content` to `name` in this process's scratch directory (made once, removed at exit)
/// and returns its path. Aborts when it cannot: the harness, not the input, is broken.
std::string scratch_file(const std::string& name, std::string_view content);
/// The scratch directory itself.
const std::string& scratch_dir();

/// Runs `body`: returns normally, or when it throws a tsd::Error of kind usage, invalid data or
/// no input (the documented answers to bad input). An Error(kInternal) or any other exception
/// is printed and aborts, which the fuzzer reports as a crash. With TSD_FUZZ_VERBOSE set in the
/// environment every answer is printed (to see what a corpus reaches).
void expect_answer(void (*body)(const std::vector<std::string>&),
                   const std::vector<std::string>& parts);

}  // namespace tsd::fuzz
