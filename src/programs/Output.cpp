#include "ompl_mcoa/programs/Output.h"

#include <stdexcept>

namespace ompl_mcoa::programs
{
    std::ofstream openOutput(const std::string &path)
    {
        std::ofstream out(path);
        if (!out)
            throw std::runtime_error("cannot write '" + path + "'");
        return out;
    }

    void checkWritten(std::ostream &out, const std::string &path)
    {
        out.flush();
        if (!out)
            throw std::runtime_error("cannot write '" + path + "'");
    }

    TableOutput::TableOutput(const std::string &path) : path_(path)
    {
        if (!path_.empty())
            file_ = openOutput(path_);
    }

    void TableOutput::finish()
    {
        checkWritten(stream(), path_.empty() ? "standard output" : path_);
    }
}  // namespace ompl_mcoa::programs
