// The one exception every mesh reader throws: where (file and line) and what went wrong.
// what() reads "FILE:LINE: PROBLEM"; line 0 means the file as a whole (cannot open, bad name).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace cautery {

//! \brief A mesh file could not be read: `file:line: problem`.
class ParseError : public std::runtime_error {
   public:
    //! \brief `line` is 1-based; 0 when the problem concerns the whole file.
    ParseError(std::string file, std::size_t line, std::string problem);

    //! \brief The file name as given to the reader.
    [[nodiscard]] const std::string& file() const noexcept { return file_; }
    //! \brief The 1-based line of the problem, or 0 for the whole file.
    [[nodiscard]] std::size_t line() const noexcept { return line_; }
    //! \brief The problem alone, without file and line.
    [[nodiscard]] const std::string& problem() const noexcept { return problem_; }

   private:
    std::string file_;
    std::size_t line_;
    std::string problem_;
};

}  // namespace cautery
