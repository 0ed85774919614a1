#include "ompl_mcoa/programs/CommandLine.h"

#include <iostream>

#include "ompl_mcoa/programs/Cli.h"
#include "ompl_mcoa/programs/Revision.h"

namespace po = boost::program_options;

namespace ompl_mcoa::programs
{
    bool readCommandLine(int argc, const char *const argv[], const po::options_description &desc, po::variables_map &vm,
                         const std::string &epilogue)
    {
        // Every program answers --version the same way.
        po::options_description all(desc);
        all.add_options()("version", kVersionOptionHelp);
        try
        {
            po::store(po::parse_command_line(argc, argv, all), vm);
            if (vm.count("version"))
            {
                const std::string path = argc > 0 && argv[0] ? argv[0] : "program";
                std::cout << versionLine(path.substr(path.find_last_of('/') + 1)) << "\n";
                return false;
            }
            if (vm.count("help"))
            {
                std::cout << all << "\n";
                if (!epilogue.empty())
                    std::cout << epilogue << "\n";
                return false;
            }
            po::notify(vm);
        }
        catch (const po::error &e)
        {
            throw BadInput(e.what());
        }
        return true;
    }
}  // namespace ompl_mcoa::programs
