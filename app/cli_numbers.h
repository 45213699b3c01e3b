// Strict numbers on the command line. CLI11 reads "-5" into an unsigned option as 2^64 - 5 and
// an empty list item ("1,,2") as nothing; these checks run on the text first, so such values
// are usage errors (exit 2, an error object under --json) naming the option.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace cautery::app {

//! \brief Digits only: no sign, no space, no exponent, not empty.
[[nodiscard]] CLI::Validator whole_number();
//! \brief whole_number() and not zero.
[[nodiscard]] CLI::Validator positive_whole_number();

//! \brief The whole numbers of an option given as texts, each a number or a comma list of them
//! ("3", "4,5"). Throws CLI::ValidationError naming `option` for an empty item ("1,,2", "1,"),
//! a sign, or a number above 2^63 - 1. (CLI11's own delimiter drops empty items silently.)
[[nodiscard]] std::vector<std::int64_t> whole_number_list(const std::vector<std::string>& texts,
                                                          const std::string& option);

}  // namespace cautery::app
