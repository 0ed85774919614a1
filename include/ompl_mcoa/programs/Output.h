#pragma once
/// \file Output.h
/// \brief Where a program's tables and files go: files opened for writing, or standard output
/// for a table without --out, with one message for a file that cannot be written.
///
/// Why: a program that cannot write its output must say so and exit with an error, never end
/// as if it had written it (a removed folder, a full disk). Each program opened its files and
/// checked them its own way, and two programs wrote the same "file or standard output" block.

#include <fstream>
#include <iostream>
#include <ostream>
#include <string>

namespace ompl_mcoa::programs
{
    /// `path` opened for writing (truncated). Throws std::runtime_error "cannot write 'PATH'".
    std::ofstream openOutput(const std::string &path);

    /// Flushes `out` and throws std::runtime_error "cannot write 'PATH'" when a write to it
    /// failed: call it after the last write.
    void checkWritten(std::ostream &out, const std::string &path);

    /// A program's table: the file `path` when it is not empty (opened at construction, see
    /// openOutput), else standard output.
    class TableOutput
    {
    public:
        explicit TableOutput(const std::string &path);
        std::ostream &stream()
        {
            return path_.empty() ? std::cout : file_;
        }
        /// checkWritten on the table (standard output included: a closed pipe is an error too).
        void finish();

    private:
        std::string path_;
        std::ofstream file_;
    };
}  // namespace ompl_mcoa::programs
