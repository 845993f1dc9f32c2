#pragma once
// Everything fieldlab-cli prints passes through one filter, so that text taken from a scene file
// or the command line (a title, an expression, a file name) can never drive the terminal: C0 and
// C1 control characters, DEL and bytes that are not UTF-8 are shown as escapes. Newlines and tabs
// pass. It also remembers why a write failed, for "cannot write the output: …".

#include <streambuf>
#include <string>
#include <string_view>

namespace fieldlab::cli {

/// text with its control characters shown as escapes: ESC as "\x1b", NUL as "\x00", a C1 control
/// such as U+009B as "\u009b", a byte that is not UTF-8 as "\xff". '\n' and '\t' are kept.
std::string printable(std::string_view text);

/// A stream buffer that writes printable(text) to another one. Works across writes that cut a
/// UTF-8 sequence in two; the destructor flushes what is left.
class PrintableStreambuf final : public std::streambuf {
public:
    explicit PrintableStreambuf(std::streambuf *target) : m_target(target) {}
    ~PrintableStreambuf() override;
    PrintableStreambuf(const PrintableStreambuf &) = delete;
    PrintableStreambuf &operator=(const PrintableStreambuf &) = delete;

    /// Writes an unfinished UTF-8 sequence as escapes (the end of the text).
    void finish();
    /// errno of the first write the target refused (0: none).
    int writeError() const { return m_writeError; }
    bool failed() const { return m_failed; }

protected:
    int_type overflow(int_type c) override;
    std::streamsize xsputn(const char *s, std::streamsize n) override;
    int sync() override;

private:
    void put(unsigned char byte);
    void send(std::string_view bytes);
    void escapePending();

    std::streambuf *m_target;
    std::string m_pending;   ///< the bytes of a UTF-8 sequence read so far
    int m_expected = 0;      ///< continuation bytes still due
    std::string m_out;       ///< printable text waiting for the target
    bool m_failed = false;
    int m_writeError = 0;
};

/// A stream buffer that refuses every write with EBADF: standard output when it was closed.
class ClosedStreambuf final : public std::streambuf {
protected:
    int_type overflow(int_type) override;
    std::streamsize xsputn(const char *, std::streamsize) override;
};

/// "the device is full", "standard output is closed", … for an errno of a failed write.
std::string describeWriteError(int error);

} // namespace fieldlab::cli
