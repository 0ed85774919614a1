#pragma once
/// \file Image.h
/// \brief Grey images for the worlds: grid maps (PGM/PPM) and UAV height maps (PGM/PPM/PNG).
///
/// One reader for every image the project loads, so that every one of them is refused the same
/// way: a malformed header, a sample above the image's maximum value, truncated data or an image
/// larger than kMaxImagePixels gives std::runtime_error "FILE: problem" (with the accepted range
/// or limit), and the size is checked before anything is allocated. It replaces ompl::PPM, which
/// loops forever on a header cut short and multiplies width * height * 3 in an int.

#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

namespace ompl_mcoa::worlds
{
    /// The largest image (width x height) any reader accepts: 4096 x 4096 pixels. A grid map of
    /// that size holds 16 MiB of cells, a height map 128 MiB of doubles; see docs/bad-input.md.
    constexpr std::size_t kMaxImagePixels = std::size_t{1} << 24;
    /// The largest width or height on its own (a 1 x 16M strip is allowed, 100001 x 1 is not).
    constexpr std::size_t kMaxImageSide = 65535;

    /// A grey image, top row first. Colour images become the mean of their channels (PNM) or
    /// libpng's luminance (PNG); alpha is dropped.
    struct GreyImage
    {
        std::size_t width{0}, height{0};
        std::uint32_t maxval{255};        ///< the largest sample value, 1..65535
        std::vector<std::uint16_t> grey;  ///< width * height samples in [0, maxval]
    };

    /// Netpbm P2 (ASCII grey), P3 (ASCII colour), P5 (binary grey) or P6 (binary colour), maxval
    /// up to 65535 (two big-endian bytes per sample above 255). \p name is used in messages.
    GreyImage parsePnm(std::istream &in, const std::string &name);
    /// A PNG through libpng (8 or 16 bit, any colour type).
    GreyImage readPng(const std::string &path);
    /// Dispatches on the extension (case-insensitive): .pgm/.ppm/.pnm -> parsePnm, .png -> readPng.
    GreyImage readGreyImage(const std::string &path);
    /// The size check every reader applies: throws std::runtime_error naming \p name, both sides
    /// and the pixel count when the image is empty or larger than the limits above.
    void checkImageSize(const std::string &name, std::uint64_t width, std::uint64_t height);
}  // namespace ompl_mcoa::worlds
