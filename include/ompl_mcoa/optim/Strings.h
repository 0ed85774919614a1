#pragma once
/// \file Strings.h
/// \brief Small string helpers every layer uses (names are matched case-insensitively across
/// the library: algorithms, planners, parameters' choices, file extensions).

#include <algorithm>
#include <cctype>
#include <sstream>
#include <string>

namespace ompl_mcoa::optim
{
    /// ASCII lower case (names and keywords only; no locale).
    inline std::string toLower(std::string s)
    {
        std::transform(s.begin(), s.end(), s.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        return s;
    }

    /// A double with 17 significant digits, so that it reads back as the same value (parameter
    /// strings, progress properties).
    inline std::string exactString(double v)
    {
        std::ostringstream s;
        s.precision(17);
        s << v;
        return s.str();
    }
}  // namespace ompl_mcoa::optim
