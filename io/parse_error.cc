// ParseError: formats the "FILE:LINE: PROBLEM" message once, at construction.
#include "io/parse_error.h"

#include <utility>

namespace cautery {

ParseError::ParseError(std::string file, std::size_t line, std::string problem)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + problem),
      file_(std::move(file)),
      line_(line),
      problem_(std::move(problem)) {}

}  // namespace cautery
