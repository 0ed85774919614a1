#include "ompl_mcoa/programs/CommandLine.h"

#include <iostream>

#include "ompl_mcoa/programs/Cli.h"

namespace po = boost::program_options;

namespace ompl_mcoa::programs
{
    bool readCommandLine(int argc, const char *const argv[], const po::options_description &desc, po::variables_map &vm,
                         const std::string &epilogue)
    {
        try
        {
            po::store(po::parse_command_line(argc, argv, desc), vm);
            if (vm.count("help"))
            {
                std::cout << desc << "\n";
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
