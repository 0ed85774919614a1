#include "ompl_mcoa/worlds/Image.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <png.h>

#include "ompl_mcoa/optim/Params.h"

namespace ompl_mcoa::worlds
{
    namespace
    {
        [[noreturn]] void fail(const std::string &name, const std::string &problem)
        {
            throw std::runtime_error(name + ": " + problem);
        }

        /// One whitespace-separated token of a PNM header or ASCII raster, skipping '#' comments;
        /// consumes the single whitespace character that ends it (the binary raster follows).
        bool token(std::istream &in, std::string &tok, const std::string &name)
        {
            constexpr std::size_t kMaxToken = 32;  // "65535" and friends; a megabyte of digits is not a header
            tok.clear();
            for (int ch; (ch = in.get()) != EOF;)
            {
                if (ch == '#' && tok.empty())
                {
                    while ((ch = in.get()) != EOF && ch != '\n' && ch != '\r')
                    {
                    }
                    continue;
                }
                if (std::isspace(ch))
                {
                    if (!tok.empty())
                        return true;
                    continue;
                }
                if (tok.size() == kMaxToken)
                    fail(name, "PNM token longer than " + std::to_string(kMaxToken) + " characters");
                tok.push_back(static_cast<char>(ch));
            }
            return !tok.empty();
        }

        /// optim's strict parser and range check, the message prefixed with the file's name.
        std::uint64_t number(const std::string &name, const std::string &what, const std::string &tok, std::uint64_t lo,
                             std::uint64_t hi)
        {
            try
            {
                return optim::parseUnsigned(what, tok, lo, hi);
            }
            catch (const std::invalid_argument &e)
            {
                fail(name, e.what());
            }
        }

        std::uint64_t headerNumber(std::istream &in, const std::string &name, const char *what, std::uint64_t lo,
                                   std::uint64_t hi)
        {
            std::string tok;
            if (!token(in, tok, name))
                fail(name, std::string("PNM header: missing ") + what);
            return number(name, "PNM header: " + std::string(what), tok, lo, hi);
        }

        std::string lowerExtension(const std::string &path)
        {
            const auto dot = path.find_last_of('.');
            const auto slash = path.find_last_of("/\\");
            if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
                return "";
            std::string e = path.substr(dot);
            std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
            return e;
        }
    }  // namespace

    void checkImageSize(const std::string &name, std::uint64_t width, std::uint64_t height)
    {
        if (width == 0 || height == 0)
            fail(name, "empty image (" + std::to_string(width) + " x " + std::to_string(height) + " pixels)");
        if (width > kMaxImageSide || height > kMaxImageSide || width * height > kMaxImagePixels)
            fail(name, "image of " + std::to_string(width) + " x " + std::to_string(height) + " = " +
                           std::to_string(width * height) + " pixels exceeds the limit of " +
                           std::to_string(kMaxImagePixels) + " pixels (4096 x 4096; at most " +
                           std::to_string(kMaxImageSide) + " per side)");
    }

    GreyImage parsePnm(std::istream &in, const std::string &name)
    {
        std::string magic;
        if (!token(in, magic, name) || (magic != "P2" && magic != "P3" && magic != "P5" && magic != "P6"))
            fail(name, "not a PNM image (expected magic P2, P3, P5 or P6, got \"" + magic.substr(0, 8) + "\")");
        const bool ascii = magic == "P2" || magic == "P3";
        const std::size_t channels = magic == "P3" || magic == "P6" ? 3 : 1;
        // Each side on its own first, so that the product cannot overflow.
        GreyImage img;
        img.width = headerNumber(in, name, "width", 1, kMaxImageSide);
        img.height = headerNumber(in, name, "height", 1, kMaxImageSide);
        checkImageSize(name, img.width, img.height);
        img.maxval = static_cast<std::uint32_t>(headerNumber(in, name, "maximum value", 1, 65535));
        const std::size_t n = img.width * img.height;
        img.grey.resize(n);
        const int bytes = img.maxval > 255 ? 2 : 1;
        std::string tok;
        for (std::size_t i = 0; i < n; ++i)
        {
            std::uint32_t sum = 0;
            for (std::size_t k = 0; k < channels; ++k)
            {
                std::uint32_t v = 0;
                if (ascii)
                {
                    if (!token(in, tok, name))
                        fail(name,
                             "image data ends after " + std::to_string(i) + " of " + std::to_string(n) + " pixels");
                    v = static_cast<std::uint32_t>(number(name,
                                                          "pixel " + std::to_string(i) + " (row " +
                                                              std::to_string(i / img.width) + ", column " +
                                                              std::to_string(i % img.width) + ")",
                                                          tok, 0, img.maxval));
                }
                else
                {
                    for (int b = 0; b < bytes; ++b)
                    {
                        const int c = in.get();
                        if (c == EOF)
                            fail(name,
                                 "image data ends after " + std::to_string(i) + " of " + std::to_string(n) + " pixels");
                        v = (v << 8) | static_cast<std::uint32_t>(c);
                    }
                    if (v > img.maxval)
                        fail(name, "pixel " + std::to_string(i) + " (row " + std::to_string(i / img.width) +
                                       ", column " + std::to_string(i % img.width) + "): sample " + std::to_string(v) +
                                       " exceeds the image's maximum value " + std::to_string(img.maxval));
                }
                sum += v;
            }
            img.grey[i] = static_cast<std::uint16_t>(sum / channels);
        }
        return img;
    }

    GreyImage readPng(const std::string &path)
    {
        png_image image{};
        image.version = PNG_IMAGE_VERSION;
        if (!png_image_begin_read_from_file(&image, path.c_str()))
            fail(path, std::string("cannot read PNG: ") + image.message);
        try
        {
            checkImageSize(path, image.width, image.height);
        }
        catch (...)
        {
            png_image_free(&image);
            throw;
        }
        // 16-bit files are read as 16-bit grey (libpng treats their samples as linear), 8-bit
        // files as 8-bit grey, so a grey height map's values come through unchanged. libpng
        // converts colour to grey (luminance) and drops alpha.
        const bool wide = (image.format & PNG_FORMAT_FLAG_LINEAR) != 0;
        image.format = wide ? PNG_FORMAT_LINEAR_Y : PNG_FORMAT_GRAY;
        GreyImage img;
        img.width = image.width;
        img.height = image.height;
        img.maxval = wide ? 65535 : 255;
        std::vector<unsigned char> buf(PNG_IMAGE_SIZE(image));
        if (!png_image_finish_read(&image, nullptr, buf.data(), 0, nullptr))
        {
            const std::string msg = image.message;
            png_image_free(&image);
            fail(path, "cannot decode PNG: " + msg);
        }
        const std::size_t n = img.width * img.height;
        img.grey.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            if (wide)
                std::memcpy(&img.grey[i], buf.data() + 2 * i, 2);  // libpng writes native png_uint_16
            else
                img.grey[i] = buf[i];
        }
        return img;
    }

    GreyImage readGreyImage(const std::string &path)
    {
        const std::string ext = lowerExtension(path);
        if (ext == ".png")
            return readPng(path);
        if (ext == ".pgm" || ext == ".ppm" || ext == ".pnm")
        {
            std::ifstream in(path, std::ios::binary);
            if (!in)
                fail(path, "cannot open the image file");
            return parsePnm(in, path);
        }
        fail(path, "unknown image type '" + ext + "' (expected .pgm, .ppm, .pnm or .png)");
    }
}  // namespace ompl_mcoa::worlds
