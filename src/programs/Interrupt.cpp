// SIGINT and SIGTERM as stop requests (Interrupt.h).
#include "ompl_mcoa/programs/Interrupt.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <exception>
#include <fcntl.h>
#include <iostream>
#include <stdexcept>
#include <unistd.h>

#include "ompl_mcoa/programs/Cli.h"

namespace ompl_mcoa::programs
{
    namespace
    {
        std::atomic<bool> flag{false};
        std::atomic<int> firstSignal{0};
        // The pipe the handler writes one byte to, for SaveOnInterrupt's thread (-1: none yet).
        std::atomic<int> wakeRead{-1}, wakeWrite{-1};
        static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
                      "the signal handler needs lock-free flags");

        extern "C" void onSignal(int signal)
        {
            const int saved = errno;
            int none = 0;
            firstSignal.compare_exchange_strong(none, signal);
            flag.store(true);
            const int fd = wakeWrite.load();
            if (fd >= 0)
            {
                const char byte = 1;
                [[maybe_unused]] const auto written = ::write(fd, &byte, 1);  // non-blocking: never waits
            }
            errno = saved;
        }

        void openWakePipe()
        {
            if (wakeRead.load() >= 0)
                return;
            int fds[2];
            if (::pipe(fds) != 0)
                return;  // SaveOnInterrupt then throws; interrupted() still works
            ::fcntl(fds[0], F_SETFD, FD_CLOEXEC);
            ::fcntl(fds[1], F_SETFD, FD_CLOEXEC);
            ::fcntl(fds[1], F_SETFL, O_NONBLOCK);
            wakeRead.store(fds[0]);
            wakeWrite.store(fds[1]);
        }

        void handle(int signal)
        {
            struct sigaction sa = {};
            sa.sa_handler = onSignal;
            sigemptyset(&sa.sa_mask);
            sa.sa_flags = SA_RESETHAND;  // a second signal of the kind takes the default action
            sigaction(signal, &sa, nullptr);
        }
    }  // namespace

    void installInterruptHandler(bool sigterm)
    {
        openWakePipe();
        static bool sigint = false, term = false;
        if (!sigint)
            handle(SIGINT);
        sigint = true;
        if (sigterm && !term)
            handle(SIGTERM);
        term = term || sigterm;
    }

    bool interrupted()
    {
        return flag.load();
    }

    int interruptExitCode()
    {
        return firstSignal.load() == SIGTERM ? kExitTerminated : kExitInterrupted;
    }

    const char *interruptSignalName()
    {
        switch (firstSignal.load())
        {
            case SIGINT:
                return "SIGINT";
            case SIGTERM:
                return "SIGTERM";
            default:
                return "";
        }
    }

    ompl::base::PlannerTerminationCondition interruptCondition()
    {
        return ompl::base::PlannerTerminationCondition([] { return flag.load(); });
    }

    SaveOnInterrupt::SaveOnInterrupt(std::function<void()> save) : save_(std::move(save))
    {
        installInterruptHandler(true);
        if (wakeRead.load() < 0)
            throw std::runtime_error("cannot create the pipe that waits for SIGINT and SIGTERM");
        waiter_ = std::thread([this] { wait(); });
    }

    SaveOnInterrupt::~SaveOnInterrupt()
    {
        finish();
        const char byte = 0;
        [[maybe_unused]] const auto written = ::write(wakeWrite.load(), &byte, 1);  // wakes wait() to end it
        waiter_.join();
    }

    void SaveOnInterrupt::beginUnit()
    {
        std::lock_guard<std::mutex> lock(mutex_);
        inUnit_ = true;
        changed_.notify_all();
    }

    void SaveOnInterrupt::endUnit()
    {
        std::lock_guard<std::mutex> lock(mutex_);  // waits for a save() in progress
        inUnit_ = false;
    }

    void SaveOnInterrupt::finish()
    {
        std::lock_guard<std::mutex> lock(mutex_);
        finished_ = true;
        inUnit_ = false;
        changed_.notify_all();
    }

    void SaveOnInterrupt::wait()
    {
        for (char byte = 0;;)
        {
            const auto n = ::read(wakeRead.load(), &byte, 1);
            if (n >= 0 || errno != EINTR)
                break;  // a byte (or an unusable pipe: then wait for finish() alone)
        }
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [this] { return finished_ || (inUnit_ && interrupted()); });
        if (finished_)
            return;
        int code = interruptExitCode();
        try
        {
            save_();
        }
        catch (const std::exception &e)
        {
            std::cerr << "cannot save the finished work after " << interruptSignalName() << ": " << e.what() << "\n";
            code = kExitNoSolution;
        }
        std::cout.flush();
        std::cerr.flush();
        ::_exit(code);  // the unit in progress (another thread) is abandoned, as documented
    }
}  // namespace ompl_mcoa::programs
