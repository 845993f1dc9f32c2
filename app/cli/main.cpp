#include "commands.h"
#include "terminal_text.h"

#include <cerrno>
#include <fcntl.h>
#include <iostream>
#include <unistd.h>

namespace {

/// Whether fd was closed by the caller (`>&-`). A closed descriptor is then held by /dev/null, so
/// that no file the command opens (a picture being written) takes its number and receives text
/// meant for the terminal.
bool reopenIfClosed(int fd)
{
    if (fcntl(fd, F_GETFD) != -1 || errno != EBADF)
        return false;
    const int null = open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY);
    if (null >= 0 && null != fd) {
        dup2(null, fd);
        close(null);
    }
    return true;
}

} // namespace

int main(int argc, char **argv)
{
    reopenIfClosed(0);
    const bool stdoutClosed = reopenIfClosed(1);
    reopenIfClosed(2);
    std::ios::sync_with_stdio(false);
    const std::vector<std::string> args(argv, argv + argc);
    fieldlab::cli::ClosedStreambuf closed;
    std::ostream closedOut(&closed);
    const int status = fieldlab::cli::runCli(args, stdoutClosed ? closedOut : std::cout, std::cerr);
    std::cout.flush();
    return status;
}
