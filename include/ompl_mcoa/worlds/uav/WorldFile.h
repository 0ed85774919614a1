#pragma once
/// \file WorldFile.h
/// \brief Reading a UAV world from a YAML (or JSON: yaml-cpp reads both) file. The format is
/// documented in docs/uav.md; data/worlds/paper-uav.yaml is the paper's world.

#include <cstddef>
#include <stdexcept>
#include <string>

#include "ompl_mcoa/worlds/uav/World.h"

namespace ompl_mcoa::worlds::uav
{
    /// Limits of the world-file format, the one source of these figures (docs/uav.md and
    /// docs/bad-input.md state them; tests/worlds/test_docs_limits.cpp checks that they agree).
    /// Coordinates and lengths in map units, |v| <= kMaxWorldCoordinate:
    constexpr double kMaxWorldCoordinate = 1e7;
    /// Cost weights (w1..w4 and the like) at most:
    constexpr double kMaxWorldWeight = 1e6;
    /// `j_inf` in [1, kMaxWorldJInf]:
    constexpr double kMaxWorldJInf = 1e15;
    /// Threats at most:
    constexpr std::size_t kMaxWorldThreats = 10000;
    /// Size of the text at most (1 MiB):
    constexpr std::size_t kMaxWorldFileBytes = std::size_t{1} << 20;
    /// Lists and mappings nested at most this deep:
    constexpr int kMaxWorldNesting = 64;

    /// A malformed world file: what() is "FILE:LINE: FIELD: problem".
    class WorldFileError : public std::runtime_error
    {
    public:
        WorldFileError(const std::string &file, int line, const std::string &field, const std::string &what);
        const std::string &file() const
        {
            return file_;
        }
        int line() const
        {
            return line_;
        }  ///< 1-based; 0 when unknown
        const std::string &field() const
        {
            return field_;
        }

    private:
        std::string file_, field_;
        int line_;
    };

    /// Parses and validates (World::validate) a world file. Relative image paths are relative
    /// to the file's folder. Throws WorldFileError naming the field and the line.
    World loadWorldFile(const std::string &path);

    /// Same from text (`origin` names it in messages; relative paths resolve against `dir`).
    World parseWorld(const std::string &text, const std::string &origin, const std::string &dir = ".");
}  // namespace ompl_mcoa::worlds::uav
