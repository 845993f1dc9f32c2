#pragma once
// Files FieldLab writes (pictures, scenes): never half-written, never over the input, and a
// failure said in words.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fieldlab {

/// What an errno of a file operation means for the user: "no space left on the device",
/// "a part of the path is not a folder", "permission denied", …
std::string describeFileError(int error);

/// Why `output` cannot be written as a new or replaced regular file, or nothing: it is a folder,
/// a device or a pipe, a loop of symbolic links, a path through something that is not a folder, or
/// the same file as one of `inputs` (same device and inode once links are followed, so a symlink, a
/// hard link or another spelling of the input is caught, whatever its name or extension).
std::optional<std::string> checkOutputFile(const std::string &output, const std::vector<std::string> &inputs = {});

/// Writes bytes to fileName through a temporary file beside it, renamed over it once complete and
/// flushed to the disk: a failure (a full disk, a missing folder) leaves any previous file as it
/// was. A symbolic link is followed: its target is replaced, the link stays. A replaced file keeps
/// its permissions; a new one gets 0666 less the umask. Returns why it failed, or nothing.
std::optional<std::string> writeFileAtomically(const std::string &fileName, std::string_view bytes);

/// A temporary file beside fileName's target (".NAME.XXXXXX" in its folder) for a writer that
/// streams (an animation): written through fd(), then commit() renames it over fileName, or the
/// destructor removes it, so a failed or cancelled write never leaves it behind.
class TemporaryOutput {
public:
    /// Checks fileName (checkOutputFile against inputs) and creates the temporary; error() says
    /// why not when fd() < 0.
    explicit TemporaryOutput(const std::string &fileName, const std::vector<std::string> &inputs = {});
    ~TemporaryOutput();
    TemporaryOutput(const TemporaryOutput &) = delete;
    TemporaryOutput &operator=(const TemporaryOutput &) = delete;

    int fd() const { return m_fd; }
    const std::string &path() const { return m_temporary; }
    const std::string &error() const { return m_error; }
    /// Gives the file fileName's permissions (or 0666 less the umask), flushes it to the disk,
    /// closes it and renames it over fileName. Returns why it failed (the temporary is then gone).
    std::optional<std::string> commit();
    /// Closes and removes the temporary (also what the destructor does when not committed).
    void discard();

private:
    std::string m_target, m_temporary, m_error;
    int m_fd = -1;
};

} // namespace fieldlab
