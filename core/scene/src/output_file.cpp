#include "fieldlab/output_file.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fieldlab {

namespace {

std::string folderOf(const std::string &path)
{
    const auto slash = path.rfind('/');
    if (slash == std::string::npos)
        return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

/// The file a write to `path` replaces: the target of a chain of links, or path itself.
std::string resolvedTarget(const std::string &path)
{
    struct stat link {};
    if (lstat(path.c_str(), &link) != 0 || !S_ISLNK(link.st_mode))
        return path;
    char *real = realpath(path.c_str(), nullptr);
    if (real == nullptr)
        return path; // a dangling link: replaced by the new file
    std::string target(real);
    std::free(real);
    return target;
}

} // namespace

std::string describeFileError(int error)
{
    switch (error) {
    case ENOSPC: return "no space left on the device";
    case EDQUOT: return "the disk quota is exceeded";
    case ENOENT: return "the folder does not exist";
    case ENOTDIR: return "a part of the path is not a folder";
    case EISDIR: return "it is a folder";
    case EACCES:
    case EPERM: return "permission denied";
    case EROFS: return "the file system is read-only";
    case ELOOP: return "a loop of symbolic links";
    case ENAMETOOLONG: return "the name is too long";
    case EFBIG: return "the file is too large";
    case EIO: return "input/output error";
    case EXDEV: return "the file is on another device than its folder";
    default: return std::strerror(error);
    }
}

std::optional<std::string> checkOutputFile(const std::string &output, const std::vector<std::string> &inputs)
{
    if (output.empty())
        return std::string("the file name is empty");
    struct stat out {};
    if (stat(output.c_str(), &out) != 0) {
        if (errno != ENOENT)
            return describeFileError(errno);
        // A new file: its folder must be one.
        struct stat folder {};
        const std::string dir = folderOf(resolvedTarget(output));
        if (stat(dir.c_str(), &folder) != 0)
            return errno == ENOENT ? "the folder '" + dir + "' does not exist" : describeFileError(errno);
        if (!S_ISDIR(folder.st_mode))
            return "'" + dir + "' is not a folder";
        return std::nullopt;
    }
    if (S_ISDIR(out.st_mode))
        return std::string("it is a folder");
    if (!S_ISREG(out.st_mode))
        return std::string("not a regular file (a device, a pipe or a socket): it would not be replaced");
    for (const std::string &input : inputs) {
        struct stat in {};
        if (stat(input.c_str(), &in) == 0 && in.st_dev == out.st_dev && in.st_ino == out.st_ino)
            return "the output is the input scene '" + input + "'";
    }
    return std::nullopt;
}

TemporaryOutput::TemporaryOutput(const std::string &fileName, const std::vector<std::string> &inputs)
{
    if (auto problem = checkOutputFile(fileName, inputs)) {
        m_error = *problem;
        return;
    }
    m_target = resolvedTarget(fileName);
    const auto slash = m_target.rfind('/');
    const std::string base = slash == std::string::npos ? m_target : m_target.substr(slash + 1);
    m_temporary = folderOf(m_target) + "/." + base + ".XXXXXX";
    m_fd = mkstemp(m_temporary.data());
    if (m_fd < 0) {
        m_error = describeFileError(errno);
        m_temporary.clear();
    }
}

TemporaryOutput::~TemporaryOutput() { discard(); }

void TemporaryOutput::discard()
{
    if (m_fd >= 0)
        close(m_fd);
    m_fd = -1;
    if (!m_temporary.empty())
        unlink(m_temporary.c_str());
    m_temporary.clear();
}

std::optional<std::string> TemporaryOutput::commit()
{
    if (m_fd < 0)
        return m_error.empty() ? std::string("the temporary file is gone") : m_error;
    auto fail = [&](int error) -> std::optional<std::string> {
        discard();
        return describeFileError(error);
    };
    struct stat existing {};
    mode_t mode;
    if (stat(m_target.c_str(), &existing) == 0) {
        mode = existing.st_mode & 07777;
    } else {
        const mode_t mask = umask(0);
        umask(mask);
        mode = 0666 & ~mask;
    }
    if (fchmod(m_fd, mode) != 0 || fsync(m_fd) != 0)
        return fail(errno);
    const int fd = m_fd;
    m_fd = -1;
    if (close(fd) != 0)
        return fail(errno);
    if (rename(m_temporary.c_str(), m_target.c_str()) != 0)
        return fail(errno);
    m_temporary.clear();
    return std::nullopt;
}

std::optional<std::string> writeFileAtomically(const std::string &fileName, std::string_view bytes)
{
    TemporaryOutput file(fileName);
    if (file.fd() < 0)
        return file.error();
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = write(file.fd(), bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            const int error = errno;
            file.discard();
            return describeFileError(error);
        }
        done += std::size_t(n);
    }
    return file.commit();
}

} // namespace fieldlab
