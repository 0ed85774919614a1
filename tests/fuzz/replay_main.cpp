// A main() for the fuzz targets where libFuzzer is not available (GCC builds): runs the target
// once on every file named on the command line or found in a named folder (the seed corpus and
// the regression inputs), so that every crash ever found stays fixed in the default test suite.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);

int main(int argc, char **argv)
{
    std::size_t runs = 0;
    for (int i = 1; i < argc; ++i)
    {
        std::vector<std::filesystem::path> files;
        if (std::filesystem::is_directory(argv[i]))
        {
            for (const auto &e : std::filesystem::directory_iterator(argv[i]))
                if (e.is_regular_file())
                    files.push_back(e.path());
        }
        else
            files.emplace_back(argv[i]);
        for (const auto &f : files)
        {
            std::ifstream in(f, std::ios::binary);
            const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
            ++runs;
        }
    }
    std::printf("replayed %zu inputs\n", runs);
    return runs > 0 ? 0 : 1;
}
