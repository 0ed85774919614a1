#pragma once
/// \file Errors.h
/// \brief What the tests of error paths share: the message an action throws.

#include <exception>
#include <functional>
#include <string>

namespace ompl_mcoa::test
{
    /// The message of the exception `f` throws ("" when it throws none).
    inline std::string errorOf(const std::function<void()> &f)
    {
        try
        {
            f();
        }
        catch (const std::exception &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace ompl_mcoa::test
